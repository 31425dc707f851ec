//! The cmake plugin build (cmake/CMakeLists.txt).
//! - Against Debian's LAMMPS, which has no PLUGIN package, configure must stop and say why.
//! - Against a LAMMPS with the PLUGIN package: when scripts/plugin-check.sh has built one (LAMMPS
//!   29 Sep 2021 from Debian's source, cached outside the repository), the plugin is built
//!   against it and `plugin load` runs of the single-spinner input must equal lmp_spinner's
//!   bitwise on 1 and 2 ranks; configure must name the missing headers when the source tree is
//!   not given. Without that cache these tests say that they skipped (CI does not build LAMMPS).
//! - Always: built headers-only (as LAMMPS's examples/plugins) against a stand-in header tree
//!   (tests/plugin_stub/include + Debian's headers), the plugin must export its entry point and
//!   leave no symbol undefined once a liblammps is loaded, as the host LAMMPS provides it.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

fn text(out: &std::process::Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

fn configure(build: &Path, extra: &[String]) -> (bool, String) {
    let _ = std::fs::remove_dir_all(build);
    let out = Command::new("cmake")
        .args(["-S", &format!("{}/cmake", root()), "-B"])
        .arg(build)
        .args(extra)
        .output()
        .expect("cmake not found: run scripts/setup.sh");
    (out.status.success(), text(&out))
}

fn flat(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The PLUGIN LAMMPS of scripts/plugin-check.sh, if it has been built.
fn cached_plugin_lammps() -> Option<PathBuf> {
    let cache = std::env::var_os("LBSPINNER_LAMMPS_CACHE").map(PathBuf::from).or_else(|| {
        let base = std::env::var_os("XDG_CACHE_HOME")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))?;
        Some(base.join("lbspinner/lammps-plugin"))
    })?;
    (cache.join("install/bin/lmp").exists() && cache.join("stamp").exists()).then_some(cache)
}

/// Say that a check did not run, and why; scripts/test.sh lists these lines at its end
/// (cargo hides a passing test's output).
fn skipped(what: &str) {
    let line = format!(
        "SKIPPED {what}: no PLUGIN LAMMPS cached (run `bash scripts/plugin-check.sh --lammps` once to \
         build LAMMPS 29 Sep 2021 with PKG_PLUGIN into ~/.cache/lbspinner/lammps-plugin; measured \
         20 min on 2 shared cores, 8 min of CPU)"
    );
    println!("{line}");
    let list = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("skipped-checks.txt");
    let mut file = std::fs::OpenOptions::new().create(true).append(true).open(&list).expect("skipped-checks.txt");
    writeln!(file, "{line}").expect("skipped-checks.txt");
}

#[test]
fn debian_lammps_without_plugin_package_is_refused_with_a_reason() {
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-debian");
    let (ok, text) = configure(&build, &[]);
    assert!(!ok, "configure should refuse Debian's LAMMPS (no PLUGIN package):\n{text}");
    let flat = flat(&text);
    assert!(
        flat.contains("has no PLUGIN package (its library defines no plugin_load)"),
        "no clear reason given:\n{text}"
    );
    assert!(flat.contains("lmp_spinner"), "the message should point to lmp_spinner:\n{text}");
}

#[test]
fn a_lammps_dir_without_a_package_is_named() {
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-none");
    let (ok, text) = configure(&build, &[format!("-DLAMMPS_DIR={}/nonexistent", root())]);
    assert!(!ok, "{text}");
    assert!(flat(&text).contains(&format!("LAMMPS_DIR={}/nonexistent holds no LAMMPSConfig.cmake", root())), "{text}");
}

#[test]
fn install_tree_without_source_tree_names_the_missing_headers() {
    let Some(cache) = cached_plugin_lammps() else { return skipped("install_tree_without_source_tree") };
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-installed-only");
    let (ok, text) = configure(&build, &[format!("-DLAMMPS_DIR={}/install/lib/cmake/LAMMPS", cache.display())]);
    assert!(!ok, "configure without the source tree should fail:\n{text}");
    let flat = flat(&text);
    assert!(flat.contains("missing LAMMPS headers lammpsplugin.h, version.h, fmt/format.h"), "{text}");
    assert!(flat.contains("-DLAMMPS_SOURCE_DIR="), "{text}");
}

#[test]
fn plugin_load_in_a_real_plugin_lammps_equals_lmp_spinner_bitwise() {
    if cached_plugin_lammps().is_none() {
        return skipped("plugin_load_in_a_real_plugin_lammps");
    }
    let out = Command::new("bash")
        .arg(format!("{}/scripts/plugin-check.sh", root()))
        .env("LMP_SPINNER", env!("CARGO_BIN_EXE_lmp_spinner"))
        .env("PLUGIN_BUILD", PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-real"))
        .env("STEPS", "1000")
        .output()
        .unwrap();
    let t = text(&out);
    println!("{t}");
    assert!(out.status.success(), "plugin-check failed:\n{t}");
    for np in [1, 2] {
        assert!(t.contains(&format!("{np} rank(s): plugin load and lmp_spinner identical")), "{t}");
    }
}

#[test]
fn plugin_builds_headers_only_and_resolves_against_liblammps() {
    let build = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-stub");
    let cargo_target = PathBuf::from(root()).join("target/plugin-cargo");
    let headers = format!("{r}/tests/plugin_stub/include;{r}/cpp/compat;/usr/include/lammps", r = root());
    let (ok, text) = configure(
        &build,
        &[format!("-DLAMMPS_HEADER_DIR={headers}"), format!("-DLBSPINNER_CARGO_TARGET_DIR={}", cargo_target.display())],
    );
    assert!(ok, "configure against the stand-in headers failed:\n{text}");
    assert!(flat(&text).contains("build type Release"), "Release should be the default:\n{text}");
    let b = Command::new("cmake").arg("--build").arg(&build).output().unwrap();
    assert!(b.status.success(), "plugin build failed:\n{}", self::text(&b));
    let so = build.join("lbspinnerplugin.so");
    let nm = Command::new("nm").args(["-D", "--defined-only"]).arg(&so).output().unwrap();
    assert!(String::from_utf8_lossy(&nm.stdout).contains("lammpsplugin_init"), "no plugin entry point");
    let ldd = Command::new("ldd")
        .arg("-r")
        .arg(&so)
        .env("LD_PRELOAD", "/usr/lib/x86_64-linux-gnu/liblammps.so.0")
        .output()
        .unwrap();
    let report = self::text(&ldd);
    let undefined: Vec<&str> = report.lines().filter(|l| l.contains("undefined symbol")).collect();
    assert!(undefined.is_empty(), "symbols no liblammps defines:\n{}", undefined.join("\n"));
}
