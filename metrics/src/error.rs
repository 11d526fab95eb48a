//! Why a metric cannot be computed from the time histories it was given.

/// A run that does not contain what the metric measures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MetricError {
    /// The histories are empty.
    #[error("no samples")]
    NoSamples,
    /// The input is not what the test applies (no step, no sine, no release …): the reason.
    #[error("{0}")]
    NotThisTest(String),
    /// Too little of the run lies in the range the metric is evaluated over.
    #[error(
        "only {count} samples with |a_y| in [{low}, {high}] m/s²: run longer or widen the band"
    )]
    TooFewSamples {
        /// Samples in the band.
        count: usize,
        /// Lower end of the band, m/s².
        low: f64,
        /// Upper end of the band, m/s².
        high: f64,
    },
}
