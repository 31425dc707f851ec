//! `tau-scan CSV... --out PNG`: the figure of the solver's `examples/tau_scan.rs` (its CSV
//! columns `d,tau,weighting,case,value,reference,error,...`): the error of the spinner's torque
//! on the wall (`spin_wall`) and of the held sphere's drag (`drag_periodic`) against tau, one
//! colour per load and weighting, d = 4 dx as lines and other resolutions as markers, with
//! dashed guides at 0 and +-5%. The axis is tau - 1/2 on a log scale, the variable the errors
//! are smooth in.

use crate::plot::{line_plot, LinePlot, Series};
use std::collections::BTreeMap;
use std::path::Path;

/// One curve: case, weighting, label and colour (r, g, b).
type Curve = (&'static str, &'static str, &'static str, (u8, u8, u8));

/// The errors in percent against tau, keyed by (case, weighting, d).
pub type Errors = BTreeMap<(String, String, u32), Vec<(f64, f64)>>;

/// The curves drawn, in legend order.
const CURVES: [Curve; 4] = [
    ("spin_wall", "eps", "spinner torque, B = eps", (31, 119, 180)),
    ("drag_periodic", "eps", "drag, B = eps", (44, 160, 44)),
    ("spin_wall", "nt", "spinner torque, NT", (255, 127, 14)),
    ("drag_periodic", "nt", "drag, NT", (214, 39, 40)),
];

/// The errors in percent of one CSV's rows, keyed by (case, weighting, d), sorted by tau.
pub fn read_errors(path: &Path) -> Result<Errors, String> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let headers = reader.headers().map_err(|e| format!("{}: {e}", path.display()))?.clone();
    let column = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| format!("{}: no column {name}", path.display()))
    };
    let (d, tau, weighting, case, error) =
        (column("d")?, column("tau")?, column("weighting")?, column("case")?, column("error")?);
    let mut out = Errors::new();
    for (line, record) in reader.records().enumerate() {
        let r = record.map_err(|e| format!("{}: {e}", path.display()))?;
        let number = |k: usize| {
            r[k].parse::<f64>().map_err(|_| format!("{} row {}: '{}' is not a number", path.display(), line + 2, &r[k]))
        };
        let key = (r[case].to_string(), r[weighting].to_string(), number(d)? as u32);
        out.entry(key).or_default().push((number(tau)?, 100.0 * number(error)?));
    }
    for points in out.values_mut() {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    Ok(out)
}

/// Draw the errors of `csvs` (one or more resolutions) into `png`.
pub fn tau_scan_figure(csvs: &[String], png: &Path) -> Result<(), String> {
    let mut errors = BTreeMap::new();
    for csv in csvs {
        errors.extend(read_errors(Path::new(csv))?);
    }
    let mut series = Vec::new();
    for (case, weighting, label, colour) in CURVES {
        for ((c, w, d), points) in &errors {
            if c != case || w != weighting {
                continue;
            }
            let shifted: Vec<(f64, f64)> = points.iter().map(|&(tau, e)| (tau - 0.5, e)).collect();
            let s = if *d == 4 {
                Series::line(format!("{label}, d = 4 dx"), shifted)
            } else {
                Series::markers(format!("{label}, d = {d} dx (dots)"), shifted)
            };
            series.push(s.coloured(colour));
        }
    }
    if series.is_empty() {
        return Err(format!("no spin_wall or drag_periodic rows in {}", csvs.join(", ")));
    }
    let taus: Vec<f64> = errors.values().flatten().map(|p| p.0 - 0.5).collect();
    let (lo, hi) = taus.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &t| (a.min(t), b.max(t)));
    for level in [5.0, 0.0, -5.0] {
        series.push(Series::guide(if level == 5.0 { "+-5%" } else { "" }, vec![(lo, level), (hi, level)]));
    }
    line_plot(
        png,
        &LinePlot {
            title: "Sphere loads against tau (superposition PSM, Re 0.01)".into(),
            xlabel: "tau - 1/2 (log scale)".into(),
            ylabel: "error against the continuum (%)".into(),
            series,
            logx: true,
            ..Default::default()
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_scan_csv_and_draws_it() {
        let dir = std::env::temp_dir().join(format!("tau_scan_fig_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("scan.csv");
        std::fs::write(
            &csv,
            "d,tau,weighting,case,value,reference,error,steps,window,steady,seconds\n\
             4,1.0,eps,spin_wall,0.76,1.2021,-0.36,250,50,true,0.1\n\
             4,0.68,eps,spin_wall,1.25,1.2021,0.045,469,67,true,0.1\n\
             8,0.68,nt,drag_periodic,1.2,1.5304,-0.2,800,67,true,0.1\n",
        )
        .unwrap();
        let e = read_errors(&csv).unwrap();
        let wall = &e[&("spin_wall".to_string(), "eps".to_string(), 4)];
        assert_eq!(wall.len(), 2);
        assert_eq!(wall[0].0, 0.68, "sorted by tau");
        assert!((wall[0].1 - 4.5).abs() < 1e-12 && (wall[1].1 + 36.0).abs() < 1e-12, "{wall:?}");
        assert!(e.contains_key(&("drag_periodic".to_string(), "nt".to_string(), 8)));
        if crate::plot::init_font().is_ok() {
            let png = dir.join("scan.png");
            tau_scan_figure(&[csv.to_string_lossy().into_owned()], &png).unwrap();
            assert!(std::fs::metadata(&png).unwrap().len() > 1000);
        }
        std::fs::write(dir.join("bad.csv"), "d,tau\n4,0.6\n").unwrap();
        let err = read_errors(&dir.join("bad.csv")).unwrap_err();
        assert!(err.contains("no column weighting"), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
