//! fix lb/spinner from Python (Debian's python3-lammps, LAMMPS 29 Sep 2021): the registration
//! library of python/ is built with cmake, `lbspinner.register(lmp)` inserts the fix into that
//! LAMMPS instance's fix map, and a short single-spinner run through `lmp.file()` must give
//! exactly lmp_spinner's numbers (thermo rows and omega, alpha and the hydrodynamic torque to 17
//! digits) on 1 and 2 ranks.

use std::path::{Path, PathBuf};
use std::process::Command;

const PYTHON: &str = "/usr/bin/python3";
const STEPS: &str = "1000";

fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

fn text(out: &std::process::Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

/// Builds liblbspinner_python.so into `dir` (once per test binary run).
fn registration_library() -> PathBuf {
    static LIB: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    LIB.get_or_init(|| {
        let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let build = tmp.join("python-build");
        let libdir = tmp.join("python-lib");
        let _ = std::fs::remove_dir_all(&build);
        let conf = Command::new("cmake")
            .args(["-S", &format!("{}/python", root()), "-B"])
            .arg(&build)
            .arg(format!("-DLBSPINNER_CARGO_TARGET_DIR={}/target/plugin-cargo", root()))
            .arg(format!("-DLBSPINNER_PYTHON_LIBRARY_DIR={}", libdir.display()))
            .output()
            .expect("cmake not found: run scripts/setup.sh");
        assert!(conf.status.success(), "configure of python/ failed:\n{}", text(&conf));
        let b = Command::new("cmake").arg("--build").arg(&build).output().unwrap();
        assert!(b.status.success(), "build of the registration library failed:\n{}", text(&b));
        let lib = libdir.join("liblbspinner_python.so");
        assert!(lib.exists(), "no {}", lib.display());
        lib
    })
    .clone()
}

fn python_has_lammps() {
    let out = Command::new(PYTHON).args(["-c", "import lammps, mpi4py"]).output().expect("no /usr/bin/python3");
    assert!(
        out.status.success(),
        "Python cannot import lammps and mpi4py: install python3-lammps and python3-mpi4py \
         (scripts/setup.sh):\n{}",
        text(&out)
    );
}

/// The numbers of a log: the thermo rows and the BITS line (17-digit omega, alpha, torque).
fn numbers(log: &str) -> Vec<String> {
    let mut rows = Vec::new();
    let mut inside = false;
    for line in log.lines() {
        let t = line.trim_start();
        if t.starts_with("Step ") {
            inside = true;
        } else if t.starts_with("Loop time") {
            inside = false;
        } else if (inside && t.starts_with(|c: char| c.is_ascii_digit())) || t.starts_with("BITS ") {
            rows.push(t.to_string());
        }
    }
    rows
}

const DRIVER: &str = "import sys
from lammps import lammps
import lbspinner
lmp = lammps(cmdargs=sys.argv[2:])
lbspinner.register(lmp)
lmp.file(sys.argv[1])
lmp.close()
";

fn wrapper(dir: &Path) -> PathBuf {
    let input = dir.join("in.compare");
    std::fs::write(
        &input,
        format!(
            "include {}/lammps-inputs/single_spinner.in
variable bits_omega format omega %.17g
variable bits_alpha format alpha %.17g
variable torque_z equal f_hydro[6]
variable bits_torque format torque_z %.17g
print \"BITS omega ${{bits_omega}} alpha ${{bits_alpha}} torque_z ${{bits_torque}}\"
",
            root()
        ),
    )
    .unwrap();
    input
}

/// Runs `program args...` on `np` ranks in `dir` and returns its log.
fn run(dir: &Path, np: usize, program: &[&str], lib: &Path) -> String {
    std::fs::create_dir_all(dir).unwrap();
    let log = dir.join("log.lammps");
    let out = Command::new("mpirun")
        .args(["-np", &np.to_string(), "--oversubscribe"])
        .args(program)
        .args(["-screen", "none", "-log"])
        .arg(&log)
        .args(["-var", "steps", STEPS, "-var", "outdir"])
        .arg(dir)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("RAYON_NUM_THREADS", "1")
        .env("PYTHONPATH", format!("{}/python", root()))
        .env("LBSPINNER_LIBRARY", lib)
        .output()
        .expect("mpirun not found");
    let log_text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(out.status.success(), "{program:?} on {np} rank(s) failed:\n{}\n{log_text}", text(&out));
    log_text
}

#[test]
fn single_spinner_through_python_equals_lmp_spinner_bitwise() {
    python_has_lammps();
    let lib = registration_library();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("python-compare");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let input = wrapper(&dir);
    let driver = dir.join("driver.py");
    std::fs::write(&driver, DRIVER).unwrap();
    let (input, driver) = (input.to_str().unwrap(), driver.to_str().unwrap());
    for np in [1, 2] {
        let builtin =
            run(&dir.join(format!("lmp_spinner_np{np}")), np, &[env!("CARGO_BIN_EXE_lmp_spinner"), "-in", input], &lib);
        let python = run(&dir.join(format!("python_np{np}")), np, &[PYTHON, driver, input], &lib);
        let (a, b) = (numbers(&builtin), numbers(&python));
        assert!(
            a.len() >= 3 && a.last().unwrap().starts_with("BITS "),
            "no thermo/BITS in lmp_spinner's log:\n{builtin}"
        );
        assert_eq!(a, b, "Python and lmp_spinner differ on {np} rank(s)");
        let omega: f64 = a.last().unwrap().split_whitespace().nth(2).unwrap().parse().unwrap();
        assert!(omega < 0.0, "the sphere should spin along -z (torque 0 0 -Ta): omega = {omega}");
        println!("{np} rank(s): {} lines identical; {}", a.len(), a.last().unwrap());
    }
}

#[test]
fn register_refuses_what_is_not_a_lammps_instance() {
    python_has_lammps();
    let lib = registration_library();
    let out = Command::new(PYTHON)
        .args([
            "-c",
            "import lbspinner\ntry:\n    lbspinner.register(42)\nexcept TypeError as e:\n    print('TypeError:', e)",
        ])
        .env("PYTHONPATH", format!("{}/python", root()))
        .env("LBSPINNER_LIBRARY", &lib)
        .output()
        .unwrap();
    let t = text(&out);
    assert!(t.contains("TypeError: lbspinner.register: expected an open lammps.lammps instance, got int"), "{t}");
}

#[test]
fn a_missing_registration_library_is_named_with_the_command_that_builds_it() {
    python_has_lammps();
    let out = Command::new(PYTHON)
        .args(["-c", "import lbspinner, lammps\nlmp = lammps.lammps(cmdargs=['-log', 'none', '-screen', 'none'])\ntry:\n    lbspinner.register(lmp)\nexcept RuntimeError as e:\n    print('RuntimeError:', e)"])
        .env("PYTHONPATH", format!("{}/python", root()))
        .env("LBSPINNER_LIBRARY", "/nonexistent/liblbspinner_python.so")
        .output()
        .unwrap();
    let t = text(&out);
    assert!(
        t.contains("RuntimeError: lbspinner: /nonexistent/liblbspinner_python.so not found")
            && t.contains("cmake -S python -B build/python && cmake --build build/python"),
        "{t}"
    );
}
