//! The plot of `docs/bench/sun.md` from the rows `penumbra bench box-stack --json` printed:
//! `cargo run --example box_stack_plot -- ROWS.json SIDES OUT.svg`.

use penumbra::io::box_stack::{plot_svg, Row};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, rows, sides, out] = args.as_slice() else {
        eprintln!("usage: box_stack_plot ROWS.json SIDES OUT.svg");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(rows).expect("readable rows");
    let rows: Vec<Row> = serde_json::from_str(&text).expect("rows of bench box-stack --json");
    let sides: usize = sides.parse().expect("6 or 12");
    std::fs::write(out, plot_svg(&rows, sides)).expect("writable");
}
