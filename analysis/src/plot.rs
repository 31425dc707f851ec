//! PNG figures with plotters' bitmap backend. Text needs a TrueType font loaded at run time:
//! `SPINNER_ANALYSIS_FONT`, else DejaVu Sans from Debian's `fonts-dejavu-core`.

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use std::path::Path;

const FONT_CANDIDATES: [&str; 4] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

/// Register the font for all text ("sans-serif"); once per process.
pub fn init_font() -> Result<(), String> {
    static DONE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    DONE.get_or_init(|| {
        let env = std::env::var("SPINNER_ANALYSIS_FONT").ok();
        let path = env
            .iter()
            .map(String::as_str)
            .chain(FONT_CANDIDATES)
            .find(|p| Path::new(p).is_file())
            .ok_or("no TrueType font found for the figures: install Debian's fonts-dejavu-core or set SPINNER_ANALYSIS_FONT=/path/to/font.ttf")?;
        let bytes = std::fs::read(path).map_err(|e| format!("cannot read font {path}: {e}"))?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| format!("{path} is not a usable TrueType font"))
    })
    .clone()
}

#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Markers instead of a line.
    pub markers: bool,
    /// Dashed grey guide line.
    pub guide: bool,
    /// A fixed colour (r, g, b) instead of the series' place along viridis.
    pub colour: Option<(u8, u8, u8)>,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), points, markers: false, guide: false, colour: None }
    }
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), points, markers: true, guide: false, colour: None }
    }
    pub fn guide(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), points, markers: false, guide: true, colour: None }
    }
    /// The same series in a fixed colour (a guide keeps its dashes).
    pub fn coloured(mut self, rgb: (u8, u8, u8)) -> Series {
        self.colour = Some(rgb);
        self
    }
}

#[derive(Clone, Debug, Default)]
pub struct LinePlot {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    pub logx: bool,
    pub logy: bool,
}

impl LinePlot {
    /// Linear axes; `log` sets log axes.
    pub fn new(
        title: impl Into<String>,
        xlabel: impl Into<String>,
        ylabel: impl Into<String>,
        series: Vec<Series>,
    ) -> Self {
        LinePlot { title: title.into(), xlabel: xlabel.into(), ylabel: ylabel.into(), series, logx: false, logy: false }
    }
    pub fn log(mut self, logx: bool, logy: bool) -> Self {
        (self.logx, self.logy) = (logx, logy);
        self
    }
}

/// A tick label on an axis spanning `span`: a value within round-off of zero is "0".
fn tick_on(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        "0".into()
    } else {
        tick(&v)
    }
}

/// Compact tick labels: 3 decimals at most, exponents outside [0.01, 1e4).
pub fn tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-2..1e4).contains(&a) {
        format!("{v:.0e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn perr<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> String + '_ {
    move |e| format!("cannot draw {}: {e:?}", path.display())
}

/// Colour number k of n along viridis (dark to light).
pub fn series_colour(k: usize, n: usize) -> RGBColor {
    if n <= 1 {
        return RGBColor(30, 60, 160);
    }
    ViridisRGB::get_color(0.9 * k as f64 / (n - 1) as f64)
}

fn bounds(p: &LinePlot) -> Option<([f64; 2], [f64; 2])> {
    let mut x = [f64::INFINITY, f64::NEG_INFINITY];
    let mut y = x;
    for s in &p.series {
        for &(a, b) in &s.points {
            if !a.is_finite() || !b.is_finite() || (p.logx && a <= 0.0) || (p.logy && b <= 0.0) {
                continue;
            }
            x = [x[0].min(a), x[1].max(a)];
            y = [y[0].min(b), y[1].max(b)];
        }
    }
    if !x[0].is_finite() {
        return None;
    }
    let pad = |r: [f64; 2], log: bool| {
        if log {
            let (a, b) = (r[0], r[1].max(r[0] * 1.0001));
            [a / 1.2, b * 1.2]
        } else {
            let scale = r[0].abs().max(r[1].abs());
            let w = r[1] - r[0];
            if scale < 1e-12 || w <= 1e-9 * scale {
                // one value (zero, or zero up to round-off): a range around it, not around the noise
                let c = if scale < 1e-12 { 0.0 } else { 0.5 * (r[0] + r[1]) };
                let half = if c == 0.0 { 1.0 } else { 0.1 * c.abs() };
                return [c - half, c + half];
            }
            [r[0] - 0.05 * w, r[1] + 0.05 * w]
        }
    };
    Some((pad(x, p.logx), pad(y, p.logy)))
}

/// A line/marker plot with labelled axes and a legend; written to `path` (PNG).
pub fn line_plot(path: &Path, p: &LinePlot) -> Result<(), String> {
    line_plot_with_legend(path, p, SeriesLabelPosition::UpperRight)
}

/// `line_plot` with the legend at `legend` (e.g. upper left for curves that rise to the right).
pub fn line_plot_with_legend(path: &Path, p: &LinePlot, legend: SeriesLabelPosition) -> Result<(), String> {
    init_font()?;
    let root = BitMapBackend::new(path, (800, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(perr(path))?;
    let Some((x, y)) = bounds(p) else {
        // Nothing to draw (e.g. a fluid at rest on log axes): say so in the figure.
        let style = TextStyle::from(("sans-serif", 24).into_font()).pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
        root.draw_text(&p.title, &style, (400, 250)).map_err(perr(path))?;
        let msg = if p.logx || p.logy { "no positive finite data for the log axes" } else { "no finite data" };
        root.draw_text(msg, &style, (400, 320)).map_err(perr(path))?;
        return root.present().map_err(perr(path));
    };
    let spans = [x[1] - x[0], y[1] - y[0]];
    match (p.logx, p.logy) {
        (false, false) => draw_lines(&root, p, x[0]..x[1], y[0]..y[1], spans, path, legend)?,
        (true, false) => draw_lines(&root, p, (x[0]..x[1]).log_scale(), y[0]..y[1], spans, path, legend)?,
        (false, true) => draw_lines(&root, p, x[0]..x[1], (y[0]..y[1]).log_scale(), spans, path, legend)?,
        (true, true) => draw_lines(&root, p, (x[0]..x[1]).log_scale(), (y[0]..y[1]).log_scale(), spans, path, legend)?,
    }
    root.present().map_err(perr(path))
}

fn draw_lines<X, Y>(
    root: &DrawingArea<BitMapBackend, Shift>,
    p: &LinePlot,
    xr: X,
    yr: Y,
    spans: [f64; 2],
    path: &Path,
    legend: SeriesLabelPosition,
) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption(&p.title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(xr, yr)
        .map_err(perr(path))?;
    chart
        .configure_mesh()
        .x_desc(&p.xlabel)
        .y_desc(&p.ylabel)
        .x_label_formatter(&|v| tick_on(*v, spans[0]))
        .y_label_formatter(&|v| tick_on(*v, spans[1]))
        .x_labels(8)
        .y_labels(8)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(perr(path))?;
    let n = p.series.iter().filter(|s| !s.guide).count();
    let mut k = 0;
    let ok = |q: &(f64, f64)| q.0.is_finite() && q.1.is_finite() && (!p.logx || q.0 > 0.0) && (!p.logy || q.1 > 0.0);
    for s in &p.series {
        let pts: Vec<(f64, f64)> = s.points.iter().cloned().filter(ok).collect();
        let colour = match s.colour {
            Some((r, g, b)) => RGBColor(r, g, b),
            None if s.guide => RGBColor(120, 120, 120),
            None => series_colour(k, n),
        };
        if !s.guide {
            k += 1;
        }
        let style = colour.stroke_width(2);
        let ann = if s.markers {
            chart.draw_series(pts.iter().map(|&q| Circle::new(q, 4, colour.filled()))).map_err(perr(path))?
        } else if s.guide {
            chart.draw_series(DashedLineSeries::new(pts.clone(), 8, 6, colour.stroke_width(2))).map_err(perr(path))?
        } else {
            chart.draw_series(LineSeries::new(pts.clone(), style)).map_err(perr(path))?
        };
        if !s.label.is_empty() {
            ann.label(s.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(3)));
        }
    }
    if p.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .position(legend)
            .draw()
            .map_err(perr(path))?;
    }
    Ok(())
}

/// A chart in the plane (both axes in d).
type PlaneChart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The axes of a chart in the plane: no grid, compact ticks.
fn plane_mesh(chart: &mut PlaneChart, xdesc: &str, ydesc: &str, path: &Path) -> Result<(), String> {
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(xdesc)
        .y_desc(ydesc)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()
        .map_err(perr(path))
}

/// The corners of `bx` in order round it.
fn box_corners(bx: &crate::geometry::PeriodicBox) -> [[f64; 2]; 4] {
    let (x0, y0, x1, y1) = (bx.lo[0], bx.lo[1], bx.lo[0] + bx.len[0], bx.lo[1] + bx.len[1]);
    [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

/// The closed outline through `corners`, a thin black line.
fn outline(chart: &mut PlaneChart, corners: &[[f64; 2]], path: &Path) -> Result<(), String> {
    let mut line: Vec<(f64, f64)> = corners.iter().map(|p| (p[0], p[1])).collect();
    line.push(line[0]);
    chart.draw_series(std::iter::once(PathElement::new(line, BLACK.stroke_width(1)))).map_err(perr(path))?;
    Ok(())
}

/// A square map (x fastest) on [-half, half]^2 coloured with viridis between its min and max
/// (`vmax` caps the top of the scale when given).
pub fn heat_map(
    path: &Path,
    title: &str,
    labels: [&str; 3],
    map: &crate::structure::gr::Map2,
    vmax: Option<f64>,
) -> Result<(), String> {
    init_font()?;
    let root = BitMapBackend::new(path, (740, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(perr(path))?;
    let (main, bar) = root.split_horizontally(600);
    let h = map.half;
    let lo = map.value.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = vmax.unwrap_or_else(|| map.value.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
    let hi = if hi > lo { hi } else { lo + 1.0 };
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(-h..h, -h..h)
        .map_err(perr(path))?;
    plane_mesh(&mut chart, labels[0], labels[1], path)?;
    let w = 2.0 * h / map.nbin as f64;
    chart
        .draw_series((0..map.nbin * map.nbin).map(|i| {
            let (ix, iy) = (i % map.nbin, i / map.nbin);
            let x0 = -h + ix as f64 * w;
            let y0 = -h + iy as f64 * w;
            let c = ViridisRGB::get_color(((map.value[i] - lo) / (hi - lo)).clamp(0.0, 1.0));
            Rectangle::new([(x0, y0), (x0 + w, y0 + w)], c.filled())
        }))
        .map_err(perr(path))?;
    colour_bar(&bar, lo, hi, labels[2], 60, path)?;
    root.present().map_err(perr(path))
}

/// A vertical viridis bar from `lo` to `hi`, labelled `label`, its tick labels in `label_area` px.
fn colour_bar(
    area: &DrawingArea<BitMapBackend, Shift>,
    lo: f64,
    hi: f64,
    label: &str,
    label_area: u32,
    path: &Path,
) -> Result<(), String> {
    let mut c = ChartBuilder::on(area)
        .margin_top(50)
        .margin_bottom(55)
        .margin_right(5)
        .y_label_area_size(label_area)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(perr(path))?;
    c.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()
        .map_err(perr(path))?;
    let n = 100;
    c.draw_series((0..n).map(|k| {
        let a = lo + (hi - lo) * k as f64 / n as f64;
        let b = lo + (hi - lo) * (k + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], ViridisRGB::get_color(k as f64 / (n - 1) as f64).filled())
    }))
    .map_err(perr(path))?;
    Ok(())
}

/// Spheres as discs in the periodic box, coloured by `value` in [0, 1] (viridis), with a colour
/// bar labelled `value_label`.
pub fn snapshot(
    path: &Path,
    title: &str,
    bx: &crate::geometry::PeriodicBox,
    pos: &[[f64; 2]],
    radius: &[f64],
    value: &[f64],
    value_label: &str,
) -> Result<(), String> {
    init_font()?;
    let root = BitMapBackend::new(path, (880, 720)).into_drawing_area();
    root.fill(&WHITE).map_err(perr(path))?;
    let (main, bar) = root.split_horizontally(720);
    let (x0, y0) = (bx.lo[0], bx.lo[1]);
    let build = |xr: std::ops::Range<f64>, yr: std::ops::Range<f64>| {
        ChartBuilder::on(&main)
            .caption(title, ("sans-serif", 22))
            .margin(10)
            .margin_top(30) // room for the spheres at the top edge below the title
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(xr, yr)
    };
    // Equal scales on both axes: measure the plotting area, then widen the range of the longer side.
    let (px, py) = build(0.0..1.0, 0.0..1.0).map_err(perr(path))?.plotting_area().dim_in_pixel();
    let scale = (px as f64 / bx.len[0]).min(py as f64 / bx.len[1]);
    let (wx, wy) = (px as f64 / scale, py as f64 / scale);
    main.fill(&WHITE).map_err(perr(path))?;
    let mut chart = build(x0..x0 + wx, y0..y0 + wy).map_err(perr(path))?;
    plane_mesh(&mut chart, "x (d)", "y (d)", path)?;
    outline(&mut chart, &box_corners(bx), path)?;
    chart
        .draw_series(pos.iter().zip(radius).zip(value).map(|((p, &r), &v)| {
            let q = bx.wrap(*p);
            let c = ViridisRGB::get_color(v.clamp(0.0, 1.0));
            Circle::new((q[0], q[1]), ((r * scale).round() as i32).max(1), c.filled())
        }))
        .map_err(perr(path))?;
    colour_bar(&bar, 0.0, 1.0, value_label, 80, path)?;
    root.present().map_err(perr(path))
}

/// Paths in the plane (equal axes), one thin line each; `bx` is outlined.
pub fn paths(
    path: &Path,
    title: &str,
    bx: &crate::geometry::PeriodicBox,
    lines: &[Vec<(f64, f64)>],
) -> Result<(), String> {
    init_font()?;
    let mut lo = [bx.lo[0], bx.lo[1]];
    let mut hi = [bx.lo[0] + bx.len[0], bx.lo[1] + bx.len[1]];
    for l in lines {
        for &(x, y) in l {
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
    }
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let root = BitMapBackend::new(path, (720, 720)).into_drawing_area();
    root.fill(&WHITE).map_err(perr(path))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(lo[0]..lo[0] + side, lo[1]..lo[1] + side)
        .map_err(perr(path))?;
    plane_mesh(&mut chart, "x (d)", "y (d)", path)?;
    outline(&mut chart, &box_corners(bx), path)?;
    let n = lines.len();
    for (k, l) in lines.iter().enumerate() {
        let c = series_colour(k, n);
        chart.draw_series(LineSeries::new(l.clone(), c.mix(0.8).stroke_width(1))).map_err(perr(path))?;
    }
    root.present().map_err(perr(path))
}

/// A contact drawn as a segment from `a` to `b` with its force (> 0 compression).
#[derive(Clone, Debug)]
pub struct ForceSegment {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub force: f64,
}

/// Force chains (Fig. 4a): spheres as light grey discs, contacts as segments, red for compression
/// and blue for tension, width proportional to |force| (up to 7 px at the largest), in the
/// (possibly tilted) periodic cell, outlined.
pub fn force_chains(
    path: &Path,
    title: &str,
    bx: &crate::io::local::TiltedBox,
    spheres: &[([f64; 2], f64)],
    segments: &[ForceSegment],
) -> Result<(), String> {
    init_font()?;
    let c = bx.corners();
    let xmin = c.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min) - 1.0;
    let xmax = c.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max) + 1.0;
    let (ymin, ymax) = (bx.lo[1] - 1.0, bx.lo[1] + bx.len[1] + 1.0);
    let root = BitMapBackend::new(path, (800, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(perr(path))?;
    let build = |xr: std::ops::Range<f64>, yr: std::ops::Range<f64>| {
        ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(xr, yr)
    };
    let (px, py) = build(0.0..1.0, 0.0..1.0).map_err(perr(path))?.plotting_area().dim_in_pixel();
    let scale = (px as f64 / (xmax - xmin)).min(py as f64 / (ymax - ymin));
    root.fill(&WHITE).map_err(perr(path))?;
    let mut chart = build(xmin..xmin + px as f64 / scale, ymin..ymin + py as f64 / scale).map_err(perr(path))?;
    plane_mesh(&mut chart, "x (d)", "y (d)", path)?;
    let grey = RGBColor(215, 215, 215);
    chart
        .draw_series(
            spheres.iter().map(|&(p, r)| Circle::new((p[0], p[1]), ((r * scale).round() as i32).max(1), grey.filled())),
        )
        .map_err(perr(path))?;
    outline(&mut chart, &c, path)?;
    let fmax = segments.iter().map(|s| s.force.abs()).fold(0.0, f64::max);
    let mut order: Vec<&ForceSegment> = segments.iter().collect();
    order.sort_by(|a, b| a.force.abs().total_cmp(&b.force.abs()));
    let compression = RGBColor(200, 30, 30);
    let tension = RGBColor(30, 70, 210);
    for s in order {
        let w = if fmax > 0.0 { 1.0 + 6.0 * s.force.abs() / fmax } else { 1.0 };
        let colour = if s.force > 0.0 { compression } else { tension };
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(s.a[0], s.a[1]), (s.b[0], s.b[1])],
                colour.stroke_width(w.round() as u32),
            )))
            .map_err(perr(path))?;
    }
    for (k, (label, colour)) in
        [("compression (force > 0)", compression), ("tension (force < 0)", tension)].into_iter().enumerate()
    {
        chart
            .draw_series(std::iter::once(PathElement::new(vec![], colour.stroke_width(3))))
            .map_err(perr(path))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(3)));
        let _ = k;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(perr(path))?;
    root.present().map_err(perr(path))
}
