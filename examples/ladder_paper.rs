//! The precision ladder on the paper's five pipeline stages, printed as Markdown tables.
//!
//! `cargo run --release --example ladder_paper [ORDER]`

use hensel_lab::study::cancellation::paper_stages;
use hensel_lab::study::ladder::{Rung, run_ladder};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let order: u32 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(4);
    for (stage, description) in paper_stages(order)? {
        let ladder = run_ladder(&stage, &description, &Rung::standard())?;
        println!("{}", ladder.to_markdown());
    }
    Ok(())
}
