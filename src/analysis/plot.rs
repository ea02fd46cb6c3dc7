//! PNG plots of an analysis (plotters, bitmap backend). Text is drawn with a TrueType font
//! loaded at run time (DejaVu Sans from the Debian package fonts-dejavu-core, which
//! scripts/setup.sh installs; `RIDE_COMFORT_FONT` names another TTF) and registered once.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use super::model::Model;
use super::report::Report;
use super::response::harmonic;
use super::spectral::{response_psd, Hooks, RoadCase};

const FONT_CANDIDATES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];
const FONT: &str = "sans-serif";
const SIZE: (u32, u32) = (1000, 700);

/// Loads and registers the font once; the error says where it looked.
pub fn ensure_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let mut paths: Vec<PathBuf> = std::env::var_os("RIDE_COMFORT_FONT")
            .map(PathBuf::from)
            .into_iter()
            .collect();
        paths.extend(FONT_CANDIDATES.iter().map(PathBuf::from));
        let path = paths.iter().find(|p| p.is_file()).ok_or_else(|| {
            format!(
                "no TrueType font found for the plots (looked at {}); install fonts-dejavu-core \
                 or set RIDE_COMFORT_FONT",
                paths
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })?;
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        register_font(FONT, FontStyle::Normal, bytes)
            .map_err(|_| format!("{} is not a usable TrueType font", path.display()))
    })
    .clone()
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;
/// Named curves of (x, y) points.
type Series = Vec<(String, Vec<(f64, f64)>)>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("plot: {e:?}")
}

/// A pixel position on the backend.
type BackendCoord = (i32, i32);
/// A chart drawn on an area of a bitmap (`'b` the bitmap's lifetime).
type Chart<'a, 'b, X, Y> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<X, Y>>;

/// One axis of a drawn panel: its title (with the unit) and its scale ("log", "linear" or
/// "category"), as drawn: `mesh` takes the titles from here.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Axis {
    pub title: String,
    pub scale: &'static str,
}

/// One panel of a plot: caption and axes (written beside the PNGs to `AXES_FILE`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Panel {
    pub caption: String,
    pub x: Axis,
    pub y: Axis,
}

impl Panel {
    fn new(caption: &str, x: (&str, &'static str), y: (&str, &'static str)) -> Panel {
        let axis = |(title, scale): (&str, &'static str)| Axis {
            title: title.to_string(),
            scale,
        };
        Panel {
            caption: caption.to_string(),
            x: axis(x),
            y: axis(y),
        }
    }
}

/// A chart's caption (text, font size) and the sizes of its x and y label areas.
struct Frame<'s> {
    caption: &'s str,
    size: u32,
    margin: u32,
    label_areas: (u32, u32),
}

/// The chart on `area` over the ranges `x`, `y`, with the frame of every plot here.
fn chart<'a, 'b, X: AsRangedCoord, Y: AsRangedCoord>(
    area: &'a Area<'b>,
    frame: Frame,
    x: X,
    y: Y,
) -> Result<Chart<'a, 'b, X::CoordDescType, Y::CoordDescType>, String> {
    ChartBuilder::on(area)
        .caption(frame.caption, (FONT, frame.size))
        .margin(frame.margin)
        .x_label_area_size(frame.label_areas.0)
        .y_label_area_size(frame.label_areas.1)
        .build_cartesian_2d(x, y)
        .map_err(err)
}

/// The mesh with its axis descriptions and label font; the caller adds formatters and draws.
fn mesh<'a, 'b, 'c, X, Y>(
    chart: &'c mut Chart<'a, 'b, X, Y>,
    x_desc: &str,
    y_desc: &str,
) -> MeshStyle<'a, 'c, X, Y, BitMapBackend<'b>>
where
    X: Ranged + ValueFormatter<X::ValueType>,
    Y: Ranged + ValueFormatter<Y::ValueType>,
    X::ValueType: std::fmt::Debug,
    Y::ValueType: std::fmt::Debug,
{
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(x_desc).y_desc(y_desc).label_style((FONT, 14));
    mesh
}

/// The series legend: font `size`, white box with a black border, at `position`.
fn legend<'a, 'b: 'a, X: Ranged, Y: Ranged>(
    chart: &mut Chart<'a, 'b, X, Y>,
    size: u32,
    position: SeriesLabelPosition,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .label_font((FONT, size))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(position)
        .draw()
        .map_err(err)
}

/// A short line of `color` for the legend.
fn swatch(color: RGBAColor) -> impl Fn(BackendCoord) -> PathElement<BackendCoord> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color)
}

/// A filled dot of `color` for the legend.
fn dot(color: RGBColor) -> impl Fn(BackendCoord) -> Circle<BackendCoord, i32> {
    move |(x, y)| Circle::new((x + 10, y), 5, color.filled())
}

/// Frequencies [Hz] evenly spaced in log.
fn hz_grid(low: f64, high: f64, count: usize) -> Vec<f64> {
    super::sweep::log_space(low, high, count)
}

/// Range of positive finite values, widened a little, for a log axis.
fn log_range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for v in values.filter(|v| v.is_finite() && *v > 0.0) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 1e-3..1.0;
    }
    let lo = lo.max(hi * 1e-8);
    lo / 1.5..hi * 1.5
}

/// Range of the finite values, from 0 when `from_zero`, padded 5 %.
fn lin_range(values: impl Iterator<Item = f64>, from_zero: bool) -> std::ops::Range<f64> {
    let v: Vec<f64> = values.filter(|v| v.is_finite()).collect();
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let lo = if from_zero { lo.min(0.0) } else { lo };
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let pad = 0.05 * (hi - lo).max(1e-12);
    lo - pad..hi + pad
}

/// One log-log panel of |y| against f.
fn log_panel(
    area: &Area,
    caption: &str,
    y_label: &str,
    series: &[(String, Vec<(f64, f64)>)],
) -> Result<Panel, String> {
    let panel = Panel::new(caption, ("frequency f [Hz]", "log"), (y_label, "log"));
    let x = log_range(series.iter().flat_map(|s| s.1.iter().map(|p| p.0)));
    let y = log_range(series.iter().flat_map(|s| s.1.iter().map(|p| p.1)));
    let frame = Frame {
        caption,
        size: 20,
        margin: 10,
        label_areas: (40, 70),
    };
    let mut chart = chart(area, frame, x.log_scale(), y.log_scale())?;
    mesh(&mut chart, &panel.x.title, &panel.y.title)
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(err)?;
    for (i, (name, points)) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(
                points.iter().copied(),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(name.as_str())
            .legend(swatch(color));
    }
    legend(&mut chart, 14, SeriesLabelPosition::MiddleRight)?;
    Ok(panel)
}

fn new_area(path: &Path) -> Result<Area<'_>, String> {
    ensure_font()?;
    let area = BitMapBackend::new(path, SIZE).into_drawing_area();
    area.fill(&WHITE).map_err(err)?;
    Ok(area)
}

/// |H| of the chosen outputs per unit of the road profile, 0.1 Hz to `f_max`.
fn responses(model: &Model, road: &RoadCase, names: &[&str], f_max: f64) -> Result<Series, String> {
    let delay = road.delay(model);
    let grid = hz_grid(0.1, f_max, 600);
    let mut out: Vec<(String, Vec<(f64, f64)>)> =
        names.iter().map(|n| (n.to_string(), Vec::new())).collect();
    for f in grid {
        let h = harmonic(model, 2.0 * PI * f)?;
        for (i, name) in names.iter().enumerate() {
            if let Some(k) = model.output_index(name) {
                out[i].1.push((f, h.to_profile(k, &delay).norm()));
            }
        }
    }
    Ok(out)
}

/// The input's unit, for labels.
fn input_unit(model: &Model) -> &'static str {
    match model.road {
        super::model::RoadInputs::AxleSlopes => "rad",
        _ => "m",
    }
}

/// Frequency responses: displacement (compliance), acceleration (inertance), suspension travel
/// and road-holding output per unit road input, log-log (Figs. 26.9, 26.15).
pub fn frequency_response(
    model: &Model,
    road: &RoadCase,
    path: &Path,
) -> Result<Vec<Panel>, String> {
    let mut drawn = Vec::new();
    let area = new_area(path)?;
    let panels = area.split_evenly((2, 2));
    let unit_in = input_unit(model);
    let displacement = model
        .coordinates
        .first()
        .map(String::as_str)
        .unwrap_or("body.z");
    let travel: Vec<&str> = [
        "suspension.deflection",
        "suspension.front.deflection",
        "suspension.rear.deflection",
        "suspension.front.moment",
        "suspension.rear.moment",
    ]
    .into_iter()
    .filter(|n| model.output(n).is_some())
    .take(2)
    .collect();
    let holding = model.road_holding_outputs();
    let groups: [(&str, Vec<&str>); 4] = [
        ("dynamic compliance", vec![displacement]),
        ("inertance", vec![model.comfort_output()]),
        ("suspension", travel),
        ("road holding", holding),
    ];
    for (panel, (title, names)) in panels.iter().zip(groups) {
        if names.is_empty() {
            continue;
        }
        let unit = model.output(names[0]).map_or("", |o| o.unit);
        let series = responses(model, road, &names, 100.0)?;
        let caption = format!("{} {title}", model.id);
        let y = format!("|H| [{unit}/{unit_in}]");
        drawn.push(log_panel(panel, &caption, &y, &series)?);
    }
    area.present().map_err(err)?;
    Ok(drawn)
}

/// PSD of the comfort output on the road (Eq. 26.5), per Hz, over the band at this speed.
pub fn response_psd_plot(
    model: &Model,
    road: &RoadCase,
    hooks: &Hooks,
    path: &Path,
) -> Result<Vec<Panel>, String> {
    let area = new_area(path)?;
    let k = model
        .output_index(model.comfort_output())
        .ok_or("no comfort output")?;
    let (w1, w2) = road.omega_band();
    let weighting = super::spectral::weightings(model, hooks)[k];
    let (mut points, mut weighted) = (Vec::new(), Vec::new());
    for f in hz_grid(w1 / (2.0 * PI), w2 / (2.0 * PI), 800) {
        // S(f) [unit²/Hz] = 2π S(ω) [unit²/(rad/s)]
        let s = 2.0 * PI * response_psd(model, road, 2.0 * PI * f, hooks)?[k];
        points.push((f, s));
        if let Some(w) = weighting {
            weighted.push((f, w.magnitude(f).powi(2) * s));
        }
    }
    let unit = &model.outputs[k].unit;
    let caption = format!(
        "{}: PSD of {} at V = {} m/s",
        model.id,
        model.comfort_output(),
        road.speed
    );
    let mut series = vec![(model.comfort_output().to_string(), points)];
    if let Some(w) = weighting {
        let name = super::iso::weighting_name(w);
        series.push((format!("|{name}|^2 S (ISO 2631-1)"), weighted));
    }
    let panel = log_panel(&area, &caption, &format!("S [({unit})^2/Hz]"), &series)?;
    area.present().map_err(err)?;
    Ok(vec![panel])
}

/// Mode shapes: each undamped mode's components over the coordinates (largest = 1).
pub fn mode_shapes(report: &Report, path: &Path) -> Result<Vec<Panel>, String> {
    let mut drawn = Vec::new();
    let root = new_area(path)?;
    let beam = beam_geometry(report);
    let (area, beam_area) = match beam {
        Some(_) => {
            let (l, r) = root.split_horizontally(SIZE.0 / 2);
            (l, Some(r))
        }
        None => (root.clone(), None),
    };
    if let (Some(geometry), Some(beam_area)) = (beam, beam_area) {
        drawn.push(beam_modes(report, geometry, &beam_area)?);
    }
    let n = report.coordinates.len();
    let caption = format!("{}: undamped mode shapes", report.model);
    let frame = Frame {
        caption: &caption,
        size: 22,
        margin: 15,
        label_areas: (60, 60),
    };
    let mut chart = chart(&area, frame, -0.5..(n as f64 - 0.5), -1.1..1.1)?;
    let names = report.coordinates.clone();
    let panel = Panel::new(
        &caption,
        ("coordinate", "category"),
        ("mode shape component [1] (largest = 1)", "linear"),
    );
    mesh(&mut chart, &panel.x.title, &panel.y.title)
        .x_labels(n)
        .x_label_formatter(&|x| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < names.len() {
                names[i as usize].clone()
            } else {
                String::new()
            }
        })
        .draw()
        .map_err(err)?;
    for (m, mode) in report.modes.iter().enumerate() {
        let color = Palette99::pick(m).to_rgba();
        let points: Vec<(f64, f64)> = mode
            .shape
            .iter()
            .enumerate()
            .map(|(i, v)| (i as f64, *v))
            .collect();
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))
            .map_err(err)?
            .label(format!("mode {}: {:.3} Hz", m + 1, mode.frequency_hz))
            .legend(swatch(color));
        chart
            .draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 5, color.filled())),
            )
            .map_err(err)?;
    }
    legend(&mut chart, 14, SeriesLabelPosition::MiddleRight)?;
    root.present().map_err(err)?;
    drawn.insert(0, panel);
    Ok(drawn)
}

/// (index of body.z, index of body.pitch, a, b) for the half cars.
fn beam_geometry(report: &Report) -> Option<(usize, usize, f64, f64)> {
    let at = |name: &str| report.coordinates.iter().position(|c| c == name);
    let param = |name: &str| {
        report
            .parameters
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.value)
    };
    Some((
        at("body.z")?,
        at("body.pitch")?,
        param("front.axle_distance")?,
        param("rear.axle_distance")?,
    ))
}

/// The body of a half car in each mode: Z_s − x θ along x (forward of the centre of mass,
/// Eq. 26.67), with the axles and each mode's node x = Z_s/θ.
fn beam_modes(
    report: &Report,
    (z, p, a, b): (usize, usize, f64, f64),
    area: &Area,
) -> Result<Panel, String> {
    // The wheelbase and a metre either side, widened to show nodes within 8 m of the CG.
    let nodes = report
        .modes
        .iter()
        .filter(|m| m.shape[p] != 0.0)
        .map(|m| m.shape[z] / m.shape[p])
        .filter(|x| x.abs() < 8.0);
    let (x0, x1) = nodes.fold((-b - 1.0, a + 1.0), |(lo, hi), x| {
        (lo.min(x - 0.5), hi.max(x + 0.5))
    });
    let panel = Panel::new(
        "body line Z_s - x theta (x forward of the CG)",
        ("x [m] (front axle at +a, rear at -b)", "linear"),
        ("displacement [1] (largest on the body = 1)", "linear"),
    );
    let frame = Frame {
        caption: &panel.caption,
        size: 18,
        margin: 15,
        label_areas: (60, 50),
    };
    let mut chart = chart(area, frame, x0..x1, -1.1..1.1)?;
    mesh(&mut chart, &panel.x.title, &panel.y.title)
        .draw()
        .map_err(err)?;
    for x in [a, -b] {
        chart
            .draw_series(LineSeries::new([(x, -1.1), (x, 1.1)], BLACK.mix(0.4)))
            .map_err(err)?;
    }
    for (m, mode) in report.modes.iter().enumerate() {
        let (zs, theta) = (mode.shape[z], mode.shape[p]);
        let line = |x: f64| zs - x * theta;
        let scale = line(x0).abs().max(line(x1).abs()).max(1e-300);
        let color = Palette99::pick(m).to_rgba();
        let node = if theta != 0.0 {
            format!(", node x = {:.2} m", zs / theta)
        } else {
            String::new()
        };
        chart
            .draw_series(LineSeries::new(
                [x0, x1].map(|x| (x, line(x) / scale)),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("mode {}{node}", m + 1))
            .legend(swatch(color));
    }
    legend(&mut chart, 13, SeriesLabelPosition::MiddleRight)?;
    Ok(panel)
}

/// a_rms versus speed (Fig. 26.16b), with the √V law through the middle point, and the ISO
/// 2631-1 weighted a_w when the sweep has it.
pub fn rms_vs_speed(report: &Report, path: &Path) -> Result<Vec<Panel>, String> {
    let points = report.speed_sweep.as_ref().ok_or("no speed sweep")?;
    let area = new_area(path)?;
    let unit = report.rms_of(report.comfort_output).map_or("", |o| o.unit);
    let data: Vec<(f64, f64)> = points.iter().map(|p| (p.x, p.comfort_rms)).collect();
    let weighted: Vec<(f64, f64)> = points
        .iter()
        .filter_map(|p| p.comfort_weighted_rms.map(|w| (p.x, w)))
        .collect();
    let mid = data[data.len() / 2];
    let law: Vec<(f64, f64)> = data
        .iter()
        .map(|(v, _)| (*v, mid.1 * (v / mid.0).sqrt()))
        .collect();
    let caption = format!(
        "{}: r.m.s. of {} versus speed",
        report.model, report.comfort_output
    );
    let frame = Frame {
        caption: &caption,
        size: 22,
        margin: 15,
        label_areas: (50, 70),
    };
    let y = lin_range(data.iter().chain(&law).chain(&weighted).map(|p| p.1), true);
    let mut chart = chart(&area, frame, lin_range(data.iter().map(|p| p.0), true), y)?;
    let panel = Panel::new(
        &caption,
        ("speed V [m/s]", "linear"),
        (&format!("r.m.s. [{unit}]"), "linear"),
    );
    mesh(&mut chart, &panel.x.title, &panel.y.title)
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(data, BLUE.stroke_width(2)))
        .map_err(err)?
        .label("spectral r.m.s. (Eq. 26.32)")
        .legend(swatch(BLUE.to_rgba()));
    chart
        .draw_series(DashedLineSeries::new(law, 6, 4, RED.stroke_width(1)))
        .map_err(err)?
        .label("proportional to sqrt(V)")
        .legend(swatch(RED.to_rgba()));
    let weighting = report
        .rms_of(report.comfort_output)
        .and_then(|o| o.weighting);
    if let (false, Some(w)) = (weighted.is_empty(), weighting) {
        chart
            .draw_series(LineSeries::new(weighted, GREEN.stroke_width(2)))
            .map_err(err)?
            .label(format!("ISO 2631-1 {w} weighted a_w"))
            .legend(swatch(GREEN.to_rgba()));
    }
    legend(&mut chart, 14, SeriesLabelPosition::UpperLeft)?;
    area.present().map_err(err)?;
    Ok(vec![panel])
}

/// Comfort versus road holding while the damping varies (Fig. 26.17), both divided by √(cV).
pub fn tradeoff(report: &Report, path: &Path) -> Result<Vec<Panel>, String> {
    let sweep = report.damping_sweep.as_ref().ok_or("no damping sweep")?;
    let area = new_area(path)?;
    let norm = (report.road.coefficient * report.road.speed).sqrt();
    let xy = |p: &super::sweep::SweepPoint| {
        (
            p.road_holding_rms.first().copied().unwrap_or(f64::NAN) / norm,
            p.comfort_rms / norm,
        )
    };
    let data: Vec<(f64, f64)> = sweep.points.iter().map(xy).collect();
    let holding = report
        .road_holding_outputs
        .first()
        .copied()
        .unwrap_or("road holding");
    let unit_x = report.rms_of(holding).map_or("", |o| o.unit);
    let unit_y = report.rms_of(report.comfort_output).map_or("", |o| o.unit);
    let caption = format!(
        "{}: comfort / road-holding trade-off, damping scaled x{:.2}..x{:.2}",
        report.model,
        sweep.points.first().map_or(0.0, |p| p.x),
        sweep.points.last().map_or(0.0, |p| p.x)
    );
    let frame = Frame {
        caption: &caption,
        size: 20,
        margin: 15,
        label_areas: (50, 80),
    };
    let mut chart = chart(
        &area,
        frame,
        lin_range(data.iter().map(|p| p.0), false),
        lin_range(data.iter().map(|p| p.1), false),
    )?;
    let x_desc = format!("{holding} r.m.s. / sqrt(cV) [{unit_x}], c in m^2/(cycles/m), V in m/s");
    let y_desc = format!("{} r.m.s. / sqrt(cV) [{unit_y}]", report.comfort_output);
    let panel = Panel::new(&caption, (&x_desc, "linear"), (&y_desc, "linear"));
    mesh(&mut chart, &panel.x.title, &panel.y.title)
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(data.clone(), BLUE.stroke_width(2)))
        .map_err(err)?
        .label("damping varied (Eqs. 26.32, 26.33)")
        .legend(swatch(BLUE.to_rgba()));
    chart
        .draw_series(data.iter().map(|p| Circle::new(*p, 3, BLUE.filled())))
        .map_err(err)?;
    // The ends and the two minima (Remark 26.5: comfort wants less damping, road holding more).
    let label = |p: &super::sweep::SweepPoint, text: String| {
        Text::new(text, xy(p), (FONT, 14).into_font().color(&BLACK))
    };
    if let (Some(first), Some(last)) = (sweep.points.first(), sweep.points.last()) {
        for p in [first, last] {
            chart
                .draw_series(std::iter::once(label(p, format!("  c x{:.2}", p.x))))
                .map_err(err)?;
        }
    }
    let min_by = |key: &dyn Fn(&super::sweep::SweepPoint) -> f64| {
        sweep.points.iter().min_by(|a, b| key(a).total_cmp(&key(b)))
    };
    let comfort_min = min_by(&|p| p.comfort_rms);
    let holding_min = min_by(&|p| p.road_holding_rms.first().copied().unwrap_or(f64::INFINITY));
    for (p, what, color) in [
        (comfort_min, "min comfort r.m.s.", GREEN),
        (holding_min, "min road-holding r.m.s.", MAGENTA),
    ] {
        if let Some(p) = p {
            chart
                .draw_series(std::iter::once(Circle::new(xy(p), 7, color.filled())))
                .map_err(err)?
                .label(format!("{what} (c x{:.2})", p.x))
                .legend(dot(color));
        }
    }
    match &sweep.optimum {
        Some(opt) => chart
            .draw_series(std::iter::once(Circle::new(xy(opt), 8, RED.filled())))
            .map_err(err)?
            .label(format!(
                "optimum damping (x{:.3}, {})",
                opt.x, sweep.optimum_basis
            ))
            .legend(dot(RED)),
        None => chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(err)?
            .label(format!("optimum damping: {}", sweep.optimum_basis))
            .legend(dot(RED)),
    };
    legend(&mut chart, 14, SeriesLabelPosition::MiddleRight)?;
    area.present().map_err(err)?;
    Ok(vec![panel])
}

/// The sidecar `write_all` writes beside the PNGs: {file name: \[panel\]} as JSON, the captions,
/// axis titles (with units) and scales of every panel as drawn.
pub const AXES_FILE: &str = "plots.json";

/// The file names `write_all` writes.
pub const FILES: [&str; 5] = [
    "frequency_response.png",
    "response_psd.png",
    "mode_shapes.png",
    "rms_vs_speed.png",
    "tradeoff.png",
];

/// Every plot into `dir` (created if missing); returns the paths written.
pub fn write_all(
    model: &Model,
    road: &RoadCase,
    hooks: &Hooks,
    report: &Report,
    dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = |name: &str| dir.join(name);
    let panels = [
        frequency_response(model, road, &path(FILES[0]))?,
        response_psd_plot(model, road, hooks, &path(FILES[1]))?,
        mode_shapes(report, &path(FILES[2]))?,
        rms_vs_speed(report, &path(FILES[3]))?,
        tradeoff(report, &path(FILES[4]))?,
    ];
    let axes: std::collections::BTreeMap<&str, Vec<Panel>> =
        FILES.into_iter().zip(panels).collect();
    let json = serde_json::to_string_pretty(&axes).map_err(|e| e.to_string())?;
    let sidecar = path(AXES_FILE);
    std::fs::write(&sidecar, json).map_err(|e| format!("{}: {e}", sidecar.display()))?;
    let mut written: Vec<PathBuf> = FILES.iter().map(|f| path(f)).collect();
    written.push(sidecar);
    Ok(written)
}
