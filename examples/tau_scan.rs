//! `tau_scan`: how the steady loads on a sphere of d = 4 dx depend on the relaxation time tau at
//! fixed physics (Stokes flow at Re 0.01 in lattice units, so only tau and d / dx change the
//! result), for both `weighting` options (B = eps, the default, and Noble-Torczynski), in the
//! three cases of `workload::TauCase`: the lone spinner on the wall against Jeffery's
//! continuum 1.2021, a sphere turning in a periodic cube against Hofmann et al., and one held in
//! a periodic cube's flow against Sangani & Acrivos. Each run steps until its load changes by
//! less than 1e-4 relative over each of two consecutive viscous times a^2 / nu.
//!
//! Prints a markdown table of the errors (load / reference - 1) and writes every run to a CSV
//! (docs/RESULTS.md, "Sphere loads against tau"; src/tau_error.rs holds the table the fix's
//! setup prints from; tests/tau_dependence.rs re-measures three points of it).
//!
//!   cargo run --release --example tau_scan [-- --d D] [--out FILE.csv] [--tau T1,T2,...]

#[path = "../tests/workload/mod.rs"]
mod workload;
use lbspinner::psm::Weighting;
use std::io::Write;
use workload::{tau_case_load, SteadyLoad, TauCase};

const TAUS: [f64; 17] = [0.51, 0.52, 0.55, 0.6, 0.64, 0.66, 0.68, 0.7, 0.72, 0.75, 0.8, 0.9, 1.0, 1.25, 1.5, 2.0, 2.5];
const MAX_STEPS: usize = 400_000;

fn weighting_name(w: Weighting) -> &'static str {
    match w {
        Weighting::SolidFraction => "eps",
        Weighting::NobleTorczynski => "nt",
    }
}

fn main() {
    let mut d = 4usize;
    let mut out = "out/tau_scan.csv".to_string();
    let mut taus = TAUS.to_vec();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| panic!("{arg} needs a value"));
        match arg.as_str() {
            "--d" => d = value().parse().expect("--d: a whole number of dx"),
            "--out" => out = value(),
            "--tau" => taus = value().split(',').map(|t| t.parse().expect("--tau: numbers")).collect(),
            _ => panic!("unknown argument {arg} (--d D, --out FILE.csv, --tau T1,T2,...)"),
        }
    }
    let weightings = [Weighting::SolidFraction, Weighting::NobleTorczynski];
    println!("sphere d = {d} dx, Re 0.01, superposition operator; error = load / reference - 1");
    let mut rows: Vec<(f64, Weighting, TauCase, SteadyLoad, f64)> = Vec::new();
    for &tau in &taus {
        for w in weightings {
            for case in TauCase::ALL {
                let start = std::time::Instant::now();
                let load = tau_case_load(case, tau, w, d, MAX_STEPS);
                let seconds = start.elapsed().as_secs_f64();
                eprintln!(
                    "tau {tau:.3} {:>3} {:>13}: {:.5} ({:+.2}%) after {} steps (window {}){} {seconds:.1} s",
                    weighting_name(w),
                    case.name(),
                    load.value,
                    100.0 * load.error,
                    load.steps,
                    load.window,
                    if load.steady { "" } else { " NOT STEADY" }
                );
                rows.push((tau, w, case, load, seconds));
            }
        }
    }
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir).expect("the CSV's folder");
    }
    let mut csv = std::fs::File::create(&out).unwrap_or_else(|e| panic!("cannot write {out}: {e}"));
    writeln!(csv, "d,tau,weighting,case,value,reference,error,steps,window,steady,seconds").unwrap();
    for (tau, w, case, l, s) in &rows {
        writeln!(
            csv,
            "{d},{tau},{},{},{:.6},{:.6},{:.6},{},{},{},{s:.2}",
            weighting_name(*w),
            case.name(),
            l.value,
            case.reference(),
            l.error,
            l.steps,
            l.window,
            l.steady
        )
        .unwrap();
    }
    let header: Vec<String> =
        weightings.iter().flat_map(|w| TauCase::ALL.map(|c| format!("{} {}", c.name(), weighting_name(*w)))).collect();
    println!("\n| tau | {} |", header.join(" | "));
    println!("|---|{}", "---|".repeat(header.len()));
    for &tau in &taus {
        let cells: Vec<String> = weightings
            .iter()
            .flat_map(|&w| TauCase::ALL.map(|c| (w, c)))
            .map(|(w, c)| {
                let (_, _, _, l, _) = rows.iter().find(|r| r.0 == tau && r.1 == w && r.2 == c).unwrap();
                format!("{:+.1}%{}", 100.0 * l.error, if l.steady { "" } else { " (not steady)" })
            })
            .collect();
        println!("| {tau} | {} |", cells.join(" | "));
    }
    println!("\nwritten {out}");
}
