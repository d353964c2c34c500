//! `csbp vision …`: colour calibration of the vision.

use std::path::PathBuf;

use clap::Subcommand;

use crate::bench::rendered_scenes::{labelled, random_scene};
use crate::sim::config::SimConfig;
use crate::sim::render::Renderer;
use crate::vision::calibration::{calibrate, CalibrationParams};
use crate::vision::hand_made::hand_made_table;
use crate::vision::table_file;
use crate::vision::LabelledFrame;
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub which: Which,
}

#[derive(Debug, Subcommand)]
pub enum Which {
    /// Build a colour table from labelled frames (`*.lfrm` files: a YUYV image and a colour class
    /// per pixel) and write it as a `*.ctab` file.
    Calibrate(CalibrateArgs),
    /// Serve the colour calibration page for a camera (a V4L2 device, a frame file or the
    /// simulated camera): the live and the classified image, click or drag to assign colours,
    /// save the table.
    CalibrationPage(super::calibration_page::CalibrationPageArgs),
}

#[derive(Debug, clap::Args)]
pub struct CalibrateArgs {
    /// Labelled-frame files.
    #[arg(long, num_args = 1.., value_name = "FILE")]
    pub frames: Vec<PathBuf>,
    /// Write the hand-made table (rules on hue, saturation and brightness) instead; no frames.
    #[arg(long, conflicts_with_all = ["frames", "rendered"])]
    pub hand_made: bool,
    /// Calibrate on this many seeded scenes rendered by the simulated camera, labelled by the
    /// renderer (varied places, head angles, lighting, motion blur).
    #[arg(long, conflicts_with = "frames", value_name = "N")]
    pub rendered: Option<u32>,
    /// Seed of the rendered scenes.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Camera profile of the rendered scenes: 2009 or 2008.
    #[arg(long, default_value_t = 2009)]
    pub generation: u16,
    /// Image size of the rendered scenes (default: the profile's).
    #[arg(long, requires = "height")]
    pub width: Option<u32>,
    #[arg(long, requires = "width")]
    pub height: Option<u32>,
    /// The colour table file to write.
    #[arg(long, value_name = "TABLE")]
    pub out: PathBuf,
    /// Votes a table cell needs to take a class.
    #[arg(long, default_value_t = CalibrationParams::default().min_votes)]
    pub min_votes: u32,
    /// How far (cells) a class spreads into colours no labelled pixel had.
    #[arg(long, default_value_t = CalibrationParams::default().fill_radius)]
    pub fill_radius: u32,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.which {
        Which::Calibrate(args) => run_calibrate(args),
        Which::CalibrationPage(args) => super::calibration_page::run(args),
    }
}

/// Seeded rendered scenes, labelled by the renderer.
fn rendered_frames(args: &CalibrateArgs, count: u32) -> anyhow::Result<Vec<LabelledFrame>> {
    use rand::SeedableRng;
    let generation = match args.generation {
        2009 => Generation::Gen2009,
        2008 => Generation::Gen2008,
        other => anyhow::bail!("--generation {other}: expected 2009 or 2008"),
    };
    let sim = SimConfig::defaults()?;
    let renderer = match (args.width, args.height) {
        (Some(width), Some(height)) => Renderer::with_resolution(generation, &sim, width, height)?,
        _ => Renderer::for_profile(generation, &sim)?,
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(args.seed);
    let mut frames = Vec::with_capacity(count as usize);
    for _ in 0..count {
        let scene = random_scene(&renderer, renderer.config(), &mut rng)?;
        frames.extend(labelled(&scene));
    }
    Ok(frames)
}

fn run_calibrate(args: CalibrateArgs) -> anyhow::Result<()> {
    let (table, summary) = if args.hand_made {
        (hand_made_table(), None)
    } else {
        let frames = match args.rendered {
            Some(count) => rendered_frames(&args, count)?,
            None => {
                anyhow::ensure!(
                    !args.frames.is_empty(),
                    "--frames: give at least one labelled-frame file (or --rendered N, or --hand-made)"
                );
                args.frames.iter().map(|file| LabelledFrame::load(file)).collect::<Result<Vec<_>, _>>()?
            }
        };
        let params = CalibrationParams { min_votes: args.min_votes, fill_radius: args.fill_radius };
        let (table, summary) = calibrate(&frames, params);
        anyhow::ensure!(summary.labelled_pixels > 0, "--frames: the frames have no labelled pixel");
        (table, Some(summary))
    };
    table_file::save(&table, &args.out)?;
    let bytes = table_file::encode(&table).len();
    if args.json {
        let value = serde_json::json!({
            "out": args.out,
            "bytes": bytes,
            "labelled_pixels": summary.as_ref().map(|s| s.labelled_pixels),
            "voted_cells": summary.as_ref().map(|s| s.voted_cells),
            "filled_cells": summary.as_ref().map(|s| s.filled_cells),
            "agreement": summary.as_ref().map(|s| s.agreement),
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        match summary {
            Some(s) => println!(
                "{}: {} bytes from {} labelled pixels ({} cells voted, {} filled); the table agrees with {:.2} % of the labels",
                args.out.display(),
                bytes,
                s.labelled_pixels,
                s.voted_cells,
                s.filled_cells,
                s.agreement * 100.0
            ),
            None => println!("{}: the hand-made table, {} bytes", args.out.display(), bytes),
        }
    }
    Ok(())
}
