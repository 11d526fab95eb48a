//! Test metrics computed from time histories, shared by `kingpin simulate`, the optimiser and the FMU's
//! online outputs (DESIGN §4): ISO 7401, ISO 4138, ISO 3888-1, returnability and ride.

pub mod iso3888;
pub mod iso4138;
pub mod iso7401;
pub mod returnability;
pub mod ride;
