//! Compiles the master's variadic FMI logger (`src/logger.c`, see there why
//! it is C) into a static library.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .std("c11")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("quadrotor_cosim_logger");
}
