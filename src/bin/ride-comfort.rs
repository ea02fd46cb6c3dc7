//! `ride-comfort analyze <modelIdentifier> [--set name=value]... [--road C] [--speed 25]
//! [--plot DIR] [--json]`: the chapter's frequency-domain analysis of one of our FMUs
//! (`ride_comfort::analysis`), with the ISO 2631-1 weighting of each output
//! (`analysis::iso::assigned_weighting`) and the isotropic left/right coherence of the two
//! tracks for the roll models unless `--unweighted` / `--tracks independent`. Exit code 0 on success, 2 on a refused argument or parameter.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use ride_comfort::analysis::plot;
use ride_comfort::analysis::report::{analyze, responses_at, Sweeps};
use ride_comfort::analysis::sweep::log_space;
use ride_comfort::analysis::{
    iso, model_ids, response, spectral::WeightingOf, Hooks, Model, RoadCase, Setting,
    RELATIVE_TOLERANCE,
};
use ride_comfort::road::{ClassLevel, RoadClass, RoadSpectrum, SpatialBand};

#[derive(Parser)]
#[command(
    name = "ride-comfort",
    about = "Ride-comfort analysis of the project's FMU models (Genta & Morello, ch. 26)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Level {
    Lower,
    Mean,
    Upper,
}

/// How the two wheel tracks of the roll models are correlated.
#[derive(Clone, Copy, ValueEnum)]
enum Tracks {
    /// The isotropic road (Dodds & Robson 1973), as RoadProfile synthesises it.
    Isotropic,
    /// Independent tracks (coherence 0) for the roll models, a single track for the half cars.
    Independent,
}

#[derive(Subcommand)]
enum Command {
    /// Natural frequencies, damping ratios, r.m.s. responses on an ISO 8608 road, plots.
    Analyze {
        /// modelIdentifier of the FMU (QuarterCar2DOF, HalfCarPitch4DOF, ...).
        model: String,
        /// A parameter by its FMU variable name, e.g. damping_coefficient=2500 (repeatable).
        #[arg(long = "set", value_name = "NAME=VALUE")]
        settings: Vec<String>,
        /// ISO 8608 road class A..H (Table 26.1).
        #[arg(long, default_value = "C")]
        road: String,
        /// Which c of the class: lower bound, geometric mean or upper bound.
        #[arg(long, value_enum, default_value = "mean")]
        level: Level,
        /// A custom roughness coefficient c [m^2/(cycles/m)] (n = 2) instead of the class.
        #[arg(long)]
        roughness: Option<f64>,
        /// Speed V [m/s].
        #[arg(long, default_value_t = 25.0)]
        speed: f64,
        /// Spatial band [cycles/m] (Eq. 26.31).
        #[arg(long, default_value_t = 0.01)]
        band_low: f64,
        #[arg(long, default_value_t = 10.0)]
        band_high: f64,
        /// Wheelbase [m] for the rear-axle delay of the roll models (half cars use theirs).
        /// Default: RoadProfile's `wheelbase` (2.66 m, Example 26.7).
        #[arg(long)]
        wheelbase: Option<f64>,
        /// Track [m] between the two wheel tracks (roll models: their slope; half cars: their
        /// coherence). Default: the model's front.track, else RoadProfile's `track_width`.
        #[arg(long)]
        track: Option<f64>,
        /// Left/right coherence of the two tracks: in the slope PSD of the roll models and the
        /// axle centreline (h_L + h_R)/2 of the half cars.
        #[arg(long, value_enum, default_value = "isotropic")]
        tracks: Tracks,
        /// Report no ISO 2631-1 weighted values (a_w).
        #[arg(long)]
        unweighted: bool,
        /// Write PNG plots into this directory (runs the sweeps).
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
        /// Run the speed and damping sweeps (Figs. 26.16, 26.17) without plotting.
        #[arg(long)]
        sweeps: bool,
        /// Also report every output's complex response at this frequency [Hz] (repeatable).
        #[arg(long = "response-at", value_name = "HZ")]
        response_at: Vec<f64>,
        /// Print JSON (schema ride-comfort-analysis/1) instead of the table.
        #[arg(long)]
        json: bool,
    },
}

fn level(l: Level) -> ClassLevel {
    match l {
        Level::Lower => ClassLevel::Lower,
        Level::Mean => ClassLevel::Mean,
        Level::Upper => ClassLevel::Upper,
    }
}

fn main() -> ExitCode {
    let Command::Analyze {
        model,
        settings,
        road,
        level: lv,
        roughness,
        speed,
        band_low,
        band_high,
        wheelbase,
        track,
        tracks,
        unweighted,
        plot: plot_dir,
        sweeps,
        response_at,
        json,
    } = Cli::parse().command;
    let run = || -> Result<(), String> {
        let settings: Vec<Setting> = settings
            .iter()
            .map(|s| s.parse())
            .collect::<Result<_, String>>()?;
        let model = Model::new(&model, &settings)?;
        let (spectrum, class) = match roughness {
            Some(c) => (RoadSpectrum::single(c, 2.0), None),
            None => {
                let class = RoadClass::from_letter(&road)
                    .ok_or_else(|| format!("road class '{road}' is not one of A..H"))?;
                let spectrum = class.spectrum(level(lv)).ok_or_else(|| {
                    format!(
                        "road class {road} has no such level (A has no lower, H no upper bound)"
                    )
                })?;
                (spectrum, Some(road.to_ascii_uppercase()))
            }
        };
        let road_default = |name: &str| {
            iso::road_profile_start(name).ok_or(format!("RoadProfile has no start for {name}"))
        };
        let track = match track.or_else(|| model.value("front.track")) {
            Some(t) => t,
            None => road_default("track_width")?,
        };
        let wheelbase = match wheelbase {
            Some(l) => l,
            None => road_default("wheelbase")?,
        };
        let case = RoadCase {
            spectrum,
            speed,
            band: SpatialBand {
                low: band_low,
                high: band_high,
            },
            wheelbase: response::wheelbase(&model, wheelbase),
            track,
        };
        case.validate()?;
        let coherence = |n: f64| case.isotropic_coherence(n);
        let hooks = Hooks {
            coherence: matches!(tracks, Tracks::Isotropic)
                .then_some(&coherence as &dyn Fn(f64) -> f64),
            weighting: (!unweighted).then_some(&iso::assigned_weighting as &WeightingOf),
        };
        let want_sweeps = sweeps || plot_dir.is_some();
        let grid = Sweeps {
            speeds: (1..=20).map(|i| 2.5 * i as f64).collect(),
            damping_scales: log_space(0.2, 5.0, 41),
        };
        let total = grid.speeds.len() + grid.damping_scales.len();
        let mut done = 0;
        let mut progress = |_: usize, _: usize| {
            done += 1;
            eprint!("\rsweeps: {done}/{total}");
            if done == total {
                eprintln!();
            }
            let _ = std::io::stderr().flush();
        };
        let mut report = analyze(
            &model,
            &case,
            class,
            &hooks,
            RELATIVE_TOLERANCE,
            want_sweeps.then_some(&grid),
            &mut progress,
        )?;
        if let (Some(c), Tracks::Isotropic) = (report.road.coherence.as_mut(), tracks) {
            *c = "isotropic";
        }
        if !response_at.is_empty() {
            report.frequency_response = Some(responses_at(&model, &case, &response_at)?);
        }
        if let Some(dir) = &plot_dir {
            for path in plot::write_all(&model, &case, &hooks, &report, dir)? {
                eprintln!("wrote {}", path.display());
            }
        }
        if json {
            let text = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
            // A closed pipe (`| head`) is not an error of the analysis.
            let _ = writeln!(std::io::stdout(), "{text}");
        } else {
            let _ = write!(std::io::stdout(), "{}", report.table());
        }
        Ok(())
    };
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("ride-comfort analyze: error: {message}");
            if message.starts_with("unknown model") {
                eprintln!("models: {}", model_ids().join(", "));
            }
            ExitCode::from(2)
        }
    }
}
