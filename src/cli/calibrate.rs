//! `csbp calibrate …`: fitting a simulator model to what the robot's own perception achieves.

use clap::Subcommand;

use crate::sim::config::PoseSource;
use crate::simulated_match::localisation_calibration::{as_toml, fit};
use crate::simulated_match::localisation_errors::measure;
use crate::simulated_match::match_args::MatchArgs;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub which: Which,
}

#[derive(Debug, Subcommand)]
pub enum Which {
    /// Plays seeded matches with the localisation filter in the loop, measures its pose errors
    /// against the truth and fits the pose model (`[localisation]` of configs/sim/perception.toml).
    Localisation(LocalisationArgs),
    /// Renders seeded scenes, has the robot's vision read them, and fits the analytic camera
    /// model (`[perception.gen2009]` of configs/sim/perception.toml) to the vision's ball, goals,
    /// poles and robots.
    Perception(PerceptionArgs),
}

#[derive(Debug, clap::Args)]
pub struct PerceptionArgs {
    /// Scenes to render.
    #[arg(long, default_value_t = 4000)]
    pub scenes: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Extra simulation parameter files (over configs/sim/*.toml).
    #[arg(long = "sim-config")]
    pub sim_configs: Vec<std::path::PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct LocalisationArgs {
    #[command(flatten)]
    pub game: MatchArgs,
    /// Matches to play (seeds seed, seed + 1, …).
    #[arg(long, default_value_t = 1)]
    pub matches: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.which {
        Which::Localisation(a) => localisation(a),
        Which::Perception(a) => perception(a),
    }
}

fn perception(args: PerceptionArgs) -> anyhow::Result<()> {
    use crate::simulated_match::perception_calibration as calibration;
    let files: Vec<&std::path::Path> = args.sim_configs.iter().map(|p| p.as_path()).collect();
    let sim = crate::sim::config::SimConfig::load(&files)?;
    let renderer = crate::sim::render::Renderer::for_profile(crate::vocabulary::robot::Generation::Gen2009, &sim)?;
    let vision = calibration::shipped_vision(&renderer)?;
    let samples = calibration::sample(&sim, &vision, args.scenes.max(1), args.seed)?;
    let shipped = &sim.perception.gen2009;
    let fitted = calibration::fit(&samples, shipped);
    if args.json {
        let json = serde_json::json!({ "fit": fitted, "shipped": shipped });
        println!("{}", serde_json::to_string_pretty(&json)?);
        return Ok(());
    }
    println!(
        "{} rendered scenes (seed {}): the ball visible to the model in {}, found by the vision in {}, {} false balls",
        fitted.scenes, args.seed, fitted.visible, fitted.found, fitted.false_balls
    );
    for bin in &fitted.by_distance {
        println!(
            "  {:.1}-{:.1} m: {:4} shown, detection {:5.1} %, per-axis error rms {:.3} m, distance error mean {:.3} m",
            bin.from_m,
            bin.to_m,
            bin.shown,
            100.0 * bin.detection_rate,
            bin.error_rms_m,
            bin.distance_error_mean_m
        );
    }
    for object in &fitted.objects {
        let name = object.kind.name();
        println!(
            "{name}s: visible to the model {}, found by the vision {}, {} false {name}s",
            object.visible, object.found, object.false_detections
        );
        for bin in object.by_distance.iter().filter(|bin| bin.shown > 0) {
            let errors = if bin.found == 0 {
                String::new()
            } else {
                format!(
                    ", per-axis error rms {:.3} m, distance error mean {:+.3} m, bearing error rms {:.3} rad",
                    bin.error_rms_m, bin.distance_error_mean_m, bin.bearing_error_rms_rad
                )
            };
            println!(
                "  {:.1}-{:.1} m: {:4} shown, detection {:5.1} %{errors}",
                bin.from_m,
                bin.to_m,
                bin.shown,
                100.0 * bin.detection_rate
            );
        }
    }
    println!("fitted [perception.gen2009] (configs/sim/perception.toml):\n{}", calibration::as_toml(&fitted.model));
    println!("shipped:\n{}", calibration::as_toml(shipped));
    Ok(())
}

fn localisation(args: LocalisationArgs) -> anyhow::Result<()> {
    let mut samples = Vec::new();
    let mut shipped = None;
    for k in 0..args.matches.max(1) {
        let game = MatchArgs { seed: args.game.seed + k, ..args.game.clone() };
        let mut setup = game.build(None)?;
        shipped.get_or_insert_with(|| setup.sim.localisation.clone());
        setup.sim.localisation.pose = PoseSource::Filter;
        let measured = measure(&setup)?;
        // Robots of different matches are different robots.
        let offset = k as usize * 100;
        samples.extend(measured.samples.into_iter().map(|mut s| {
            s.robot += offset;
            s
        }));
    }
    let shipped = shipped.ok_or_else(|| anyhow::anyhow!("no match was played"))?;
    let fitted = fit(&samples, &shipped);
    if args.json {
        let json = serde_json::json!({ "fit": fitted, "shipped": shipped, "matches": args.matches.max(1) });
        println!("{}", serde_json::to_string_pretty(&json)?);
        return Ok(());
    }
    let s = &fitted.summary;
    println!(
        "localisation filter in {} match(es), {} samples (one per robot and camera frame)",
        args.matches.max(1),
        s.samples
    );
    println!(
        "  position error p50 {:.3} m, p95 {:.3} m; heading error p50 {:.3} rad, p95 {:.3} rad; no pose published {:.1} %",
        s.position_p50_m,
        s.position_p95_m,
        s.heading_p50_rad,
        s.heading_p95_rad,
        100.0 * s.unpublished_share
    );
    println!("  jumps (error >= {} m): {}", shipped.jump_threshold, fitted.jumps);
    println!("fitted [localisation] (configs/sim/perception.toml):\n{}", as_toml(&fitted.model));
    println!("shipped:\n{}", as_toml(&shipped));
    Ok(())
}
