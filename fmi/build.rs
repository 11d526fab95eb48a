//! Compiles the importer's C logger shim: stable Rust can call C-variadic functions but cannot define
//! one, and the importer must hand a variadic `fmi2CallbackLogger` to foreign FMUs.
fn main() {
    println!("cargo:rerun-if-changed=csrc/import_logger.c");
    cc::Build::new()
        .file("csrc/import_logger.c")
        .warnings(true)
        .compile("fmi_import_logger");
}
