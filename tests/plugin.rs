//! The cmake plugin build (cmake/CMakeLists.txt). Against Debian's LAMMPS, which has no PLUGIN
//! package, configure must stop and say why. Against a LAMMPS that has it, configure and build
//! must succeed: here a stand-in package (tests/plugin_stub: Debian's liblammps and headers plus
//! a stub of the plugin header) takes that role, and the built plugin must export its entry
//! point with no undefined symbols left against liblammps and MPI.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

fn configure(build: &Path, extra: &[String]) -> (bool, String) {
    let _ = std::fs::remove_dir_all(build);
    let out = Command::new("cmake")
        .args(["-S", &format!("{}/cmake", root()), "-B"])
        .arg(build)
        .args(extra)
        .output()
        .expect("cmake not found: run scripts/setup.sh");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    (out.status.success(), text)
}

#[test]
fn debian_lammps_without_plugin_package_is_refused_with_a_reason() {
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-debian");
    let (ok, text) = configure(&build, &[]);
    if Path::new("/usr/include/lammps/lammpsplugin.h").exists() {
        assert!(ok, "a LAMMPS with the PLUGIN package is installed; configure failed:\n{text}");
        return;
    }
    assert!(!ok, "configure should refuse a LAMMPS without PLUGIN:\n{text}");
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(flat.contains("has no PLUGIN package"), "no clear reason given:\n{text}");
    assert!(flat.contains("lmp_spinner"), "the message should point to lmp_spinner:\n{text}");
}

#[test]
fn plugin_builds_against_a_lammps_with_the_plugin_package() {
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-stub");
    let cargo_target = PathBuf::from(root()).join("target/plugin-cargo");
    let (ok, text) = configure(
        &build,
        &[
            format!("-DLAMMPS_DIR={}/tests/plugin_stub/lib/cmake/LAMMPS", root()),
            format!("-DLBSPINNER_CARGO_TARGET_DIR={}", cargo_target.display()),
        ],
    );
    assert!(ok, "configure against the stand-in failed:\n{text}");
    let b = Command::new("cmake").arg("--build").arg(&build).output().unwrap();
    assert!(
        b.status.success(),
        "plugin build failed:\n{}{}",
        String::from_utf8_lossy(&b.stdout),
        String::from_utf8_lossy(&b.stderr)
    );
    let so = build.join("lbspinnerplugin.so");
    assert!(so.exists());
    let nm = Command::new("nm").args(["-D", "--defined-only"]).arg(&so).output().unwrap();
    assert!(String::from_utf8_lossy(&nm.stdout).contains("lammpsplugin_init"), "no plugin entry point");
    let ldd = Command::new("ldd").arg("-r").arg(&so).output().unwrap();
    let report = format!("{}{}", String::from_utf8_lossy(&ldd.stdout), String::from_utf8_lossy(&ldd.stderr));
    let undefined: Vec<&str> = report.lines().filter(|l| l.contains("undefined symbol")).collect();
    assert!(undefined.is_empty(), "undefined symbols in the plugin:\n{}", undefined.join("\n"));
}
