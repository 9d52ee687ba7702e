//! `engage schema`: the feature catalogue and the label set, as a table or JSON.

use clap::Args;
use engage::catalogue::{catalogue, Label};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct SchemaArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(_ctx: &Context, args: SchemaArgs) -> anyhow::Result<Outcome> {
    let cat = catalogue();
    if args.json {
        let labels: Vec<_> = Label::ALL
            .iter()
            .map(|l| {
                serde_json::json!({
                    "name": l.as_str(),
                    "description": l.description(),
                    "three_class": l.three_class().map(|x| x.as_str()),
                })
            })
            .collect();
        let v = serde_json::json!({
            "features": cat.features,
            "multimodal": cat.multimodal().iter().map(|f| &f.name).collect::<Vec<_>>(),
            "telemeter": cat.telemeter().iter().map(|f| &f.name).collect::<Vec<_>>(),
            "labels": labels,
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(Outcome::Ok);
    }
    println!(
        "{:>3}  {:<20} {:<11} {:<7} {:<16} {:>6} {:>7} {:>4} {:>4}",
        "#", "name", "group", "unit", "sensor", "Hz", "neutral", "mm", "tel"
    );
    for f in &cat.features {
        let group = serde_json::to_value(f.group)?
            .as_str()
            .unwrap_or_default()
            .to_string();
        println!(
            "{:>3}  {:<20} {:<11} {:<7} {:<16} {:>6} {:>7} {:>4} {:>4}",
            f.index,
            f.name,
            group,
            f.unit,
            f.sensor,
            f.rate_hz,
            f.neutral,
            f.multimodal_rank.map(|r| r.to_string()).unwrap_or_default(),
            if f.telemeter { "yes" } else { "" }
        );
    }
    println!("\nlabels (5 classes; 3-class map of the second experiment):");
    for l in Label::ALL {
        let three = l.three_class().map(|x| x.as_str()).unwrap_or("(dropped)");
        println!("  {:<15} -> {:<15} {}", l.as_str(), three, l.description());
    }
    Ok(Outcome::Ok)
}
