//! The cmake plugin build: it configures and builds against a LAMMPS with the PLUGIN package,
//! and otherwise stops at configure time saying why. Debian's LAMMPS has no PLUGIN package, so
//! here the test checks that message (and would build the plugin where one is installed).

use std::process::Command;

#[test]
fn plugin_build_configures_or_says_why_not() {
    let root = env!("CARGO_MANIFEST_DIR");
    let build = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plugin-build");
    let _ = std::fs::remove_dir_all(&build);
    let out = Command::new("cmake")
        .args(["-S", &format!("{root}/cmake"), "-B"])
        .arg(&build)
        .output()
        .expect("cmake not found: run scripts/setup.sh");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let has_plugin_lammps = std::path::Path::new("/usr/include/lammps/lammpsplugin.h").exists();
    if has_plugin_lammps {
        assert!(out.status.success(), "configure failed:\n{text}");
        let b = Command::new("cmake").args(["--build"]).arg(&build).output().unwrap();
        assert!(b.status.success(), "plugin build failed:\n{}", String::from_utf8_lossy(&b.stderr));
        assert!(build.join("lbspinnerplugin.so").exists());
    } else {
        assert!(!out.status.success(), "configure should refuse a LAMMPS without PLUGIN:\n{text}");
        let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains("has no PLUGIN package"), "no clear reason given:\n{text}");
        assert!(flat.contains("lmp_spinner"), "the message should point to lmp_spinner:\n{text}");
    }
}
