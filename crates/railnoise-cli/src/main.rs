//! `railnoise`: impact forces from railway wheel flats, from a scenario file. The commands are
//! in the `railnoise_cli` library; see its documentation for the exit codes.

use std::process::ExitCode;

fn main() -> ExitCode {
    railnoise_cli::memory::keep_freed_memory();
    ExitCode::from(railnoise_cli::main_with(std::env::args_os()))
}
