//! The `penumbra` command-line tool.
#![forbid(unsafe_code)]

use penumbra::io::stab_json::run_stab;
use penumbra::num::Q;
use std::process::ExitCode;

const USAGE: &str =
    "usage: penumbra stab FILE      lines through four lines or segments (JSON in, JSON out)
       penumbra --help";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["stab", file] => {
            let bytes = match std::fs::read(file) {
                Ok(b) => b,
                Err(e) => return fail(&format!("cannot read {file}: {e}")),
            };
            let Ok(text) = String::from_utf8(bytes) else {
                return fail(&format!("{file}: not UTF-8 text"));
            };
            match run_stab::<Q>(&text) {
                Ok(v) => {
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&v).expect("serializable")
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(&format!("{file}: {e}")),
            }
        }
        ["--help"] | ["-h"] => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        _ => fail(USAGE),
    }
}

fn fail(msg: &str) -> ExitCode {
    eprintln!("penumbra: {msg}");
    ExitCode::from(2)
}
