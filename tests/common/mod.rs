//! Helpers of the integration tests: run `lmp_spinner` on an input, on N ranks, and read the
//! thermo table from its log.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root: the protocol inputs are run from here.
pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");

pub fn lmp() -> &'static str {
    env!("CARGO_BIN_EXE_lmp_spinner")
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub struct Run {
    pub ok: bool,
    pub code: Option<i32>,
    /// Screen output and the log, concatenated.
    pub text: String,
    pub stdout: String,
    pub log: String,
}

/// `lmp_spinner` on `np` ranks (`np = 0`: without mpirun) in `dir`, one thread a rank, OpenMPI
/// allowed to run as root and to oversubscribe.
pub fn lmp_command(np: usize, dir: &Path) -> Command {
    let mut cmd = if np == 0 {
        Command::new(lmp())
    } else {
        let mut c = Command::new("mpirun");
        c.args(["-np", &np.to_string(), "--oversubscribe", lmp()]);
        c
    };
    cmd.current_dir(dir)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("OMPI_MCA_rmaps_base_oversubscribe", "1")
        .env("RAYON_NUM_THREADS", "1");
    cmd
}

/// Run `input` with `np` ranks (`np = 0`: without mpirun) in `dir`, with extra command-line
/// flags `flags`.
pub fn run_lammps(dir: &Path, np: usize, input: &str, flags: &[&str]) -> Run {
    let input_path = dir.join("in.test");
    std::fs::write(&input_path, input).unwrap();
    let mut cmd = lmp_command(np, dir);
    cmd.args(["-in", "in.test", "-log", "log.test"]).args(flags);
    let out: Output = cmd.output().expect("failed to start lmp_spinner");
    let log = std::fs::read_to_string(dir.join("log.test")).unwrap_or_default();
    let text = format!("{}\n{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr), log);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    Run { ok: out.status.success(), code: out.status.code(), text, stdout, log }
}

/// The rows of every thermo table in a log (lines between the `Step` header and `Loop time`).
pub fn thermo(log: &str) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    let mut inside = false;
    for line in log.lines() {
        let t = line.trim_start();
        if t.starts_with("Step") {
            inside = true;
            continue;
        }
        if t.starts_with("Loop time") {
            inside = false;
            continue;
        }
        if inside {
            let row: Result<Vec<f64>, _> = t.split_whitespace().map(str::parse::<f64>).collect();
            if let Ok(row) = row {
                if !row.is_empty() {
                    rows.push(row);
                }
            }
        }
    }
    rows
}

/// A small granular box of spheres of diameter 1 in a 6 x 6 x 3 box (boundary p p f), with
/// `fix_line` as the fix lb/spinner command and `extra` appended before the run.
pub fn granular_input(atoms: &[[f64; 3]], fix_line: &str, extra: &str, steps: usize) -> String {
    let mut s = String::from(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         region box block 0 6 0 6 0 3\ncreate_box 1 box\n",
    );
    for a in atoms {
        s.push_str(&format!("create_atoms 1 single {} {} {}\n", a[0], a[1], a[2]));
    }
    s.push_str(
        "set type 1 diameter 1.0 density 1.0\n\
         pair_style granular\npair_coeff * * hooke 1000 0 tangential linear_nohistory 0 0\n\
         fix nve all nve/sphere\ntimestep 0.001\n",
    );
    s.push_str(fix_line);
    s.push('\n');
    s.push_str(extra);
    s.push_str(&format!("\nrun {steps}\n"));
    s
}

pub fn assert_close(a: f64, b: f64, rel: f64, what: &str) {
    let scale = a.abs().max(b.abs()).max(1e-300);
    assert!((a - b).abs() <= rel * scale, "{what}: {a} vs {b} (rel tol {rel})");
}

/// Two runs' thermo rows `step, fluid mass, then per sphere x, y and per_sphere - 2 more
/// columns` agree: the mass to round-off, positions to 1e-10 and the other columns to 1e-10
/// relative (of at least 1e-3).
pub fn assert_same_trajectories(a: &[Vec<f64>], b: &[Vec<f64>], per_sphere: usize) {
    assert_eq!(a.len(), b.len());
    for (p, q) in a.iter().zip(b) {
        assert_close(p[1], q[1], 1e-13, "fluid mass");
        for (k, (u, v)) in p[2..].iter().zip(&q[2..]).enumerate() {
            let scale = if k % per_sphere < 2 { 1.0 } else { u.abs().max(1e-3) };
            assert!((u - v).abs() <= 1e-10 * scale, "column {k} at step {}: {u} vs {v}", p[0]);
        }
    }
}

/// A run's exit and its screen output and error stream.
pub struct Out {
    pub ok: bool,
    pub code: Option<i32>,
    pub text: String,
}

/// The command that runs `lammps-inputs/<input>` from the repository root on `np` ranks (0: no
/// mpirun) with `-var name value` pairs, LAMMPS's screen output off unless `screen`; the
/// inputs write their own log into their outdir.
pub fn input_command(input: &str, np: usize, vars: &[(&str, String)], screen: bool) -> Command {
    let mut cmd = lmp_command(np, Path::new(ROOT));
    cmd.args(["-in", &format!("lammps-inputs/{input}"), "-log", "none"]);
    if !screen {
        cmd.args(["-screen", "none"]);
    }
    for (k, v) in vars {
        cmd.args(["-var", k, v]);
    }
    cmd
}

pub fn finished(mut cmd: Command) -> Out {
    let out = cmd.output().expect("failed to start lmp_spinner");
    let text = format!("{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    Out { ok: out.status.success(), code: out.status.code(), text }
}

/// Run `input` (see `input_command`) and collect its status and output.
pub fn run_input(input: &str, np: usize, vars: &[(&str, String)]) -> Out {
    finished(input_command(input, np, vars, false))
}

/// As `run_input` on one rank, with LAMMPS's screen output in `text`.
pub fn run_input_on_screen(input: &str, vars: &[(&str, String)]) -> Out {
    finished(input_command(input, 0, vars, true))
}

pub fn v(name: &str, value: impl ToString) -> (&str, String) {
    (name, value.to_string())
}

pub fn path(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}
