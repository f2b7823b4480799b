//! `railnoise`: impact forces from railway wheel flats, from a scenario file. The commands are
//! in the `railnoise_cli` library; see its documentation for the exit codes.

use std::process::ExitCode;

fn main() -> ExitCode {
    ExitCode::from(railnoise_cli::main_with(std::env::args_os()))
}
