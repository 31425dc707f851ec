//! Builds the C++ side (the fix and the driver's registration), the cxx bridge, and bindgen's
//! bindings to LAMMPS's C library header; links Debian's liblammps.

use std::path::PathBuf;
use std::process::Command;

const LAMMPS_INCLUDE: &str = "/usr/include/lammps";

/// MPI include directories from `mpicxx --showme:incdirs`, with Debian's OpenMPI as fallback.
fn mpi_include_dirs() -> Vec<String> {
    let out = Command::new("mpicxx").arg("--showme:incdirs").output();
    match out {
        Ok(o) if o.status.success() => {
            String::from_utf8_lossy(&o.stdout).split_whitespace().map(str::to_string).collect()
        }
        _ => vec!["/usr/lib/x86_64-linux-gnu/openmpi/include".into()],
    }
}

fn main() {
    println!("cargo:rustc-check-cfg=cfg(lbspinner_driver)");
    println!("cargo:rerun-if-env-changed=LBSPINNER_BRIDGE_ONLY");
    if std::env::var_os("LBSPINNER_BRIDGE_ONLY").is_some() {
        // plugin build (cmake/): only the bridge; the fix is compiled there against the LAMMPS
        // that loads it, and there is no driver.
        cxx_build::bridge("src/bridge.rs").std("c++17").compile("lbspinner_bridge");
        println!("cargo:rerun-if-changed=src/bridge.rs");
        return;
    }
    println!("cargo:rustc-cfg=lbspinner_driver");
    let lammps_include = std::env::var("LAMMPS_INCLUDE_DIR").unwrap_or_else(|_| LAMMPS_INCLUDE.into());
    if !PathBuf::from(&lammps_include).join("library.h").exists() {
        panic!(
            "LAMMPS headers not found in {lammps_include}: install Debian's liblammps-dev \
             (run scripts/setup.sh) or set LAMMPS_INCLUDE_DIR"
        );
    }
    let mpi_dirs = mpi_include_dirs();

    let mut bridge = cxx_build::bridge("src/bridge.rs");
    bridge
        .file("cpp/fix_lb_spinner.cpp")
        .file("cpp/driver.cpp")
        .include("cpp/compat")
        .include("cpp")
        .include(&lammps_include)
        .define("LAMMPS_SMALLBIG", None)
        .define("OMPI_SKIP_MPICXX", None)
        .std("c++17")
        .flag_if_supported("-Wno-unused-parameter");
    for dir in &mpi_dirs {
        bridge.include(dir);
    }
    bridge.compile("lbspinner_cpp");

    let mut clang_args = vec!["-DLAMMPS_LIB_MPI".to_string(), format!("-I{lammps_include}")];
    clang_args.extend(mpi_dirs.iter().map(|d| format!("-I{d}")));
    let bindings = bindgen::Builder::default()
        .header(format!("{lammps_include}/library.h"))
        .clang_args(&clang_args)
        .allowlist_function("lammps_.*")
        .blocklist_type("MPI_Comm")
        .blocklist_type("ompi_communicator_t")
        .generate()
        .expect("bindgen could not read LAMMPS's library.h");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    bindings.write_to_file(out.join("lammps_bindings.rs")).expect("write bindings");

    println!("cargo:rustc-link-lib=dylib=lammps");
    println!("cargo:rustc-link-lib=dylib=mpi_cxx");
    for f in
        ["src/bridge.rs", "cpp/fix_lb_spinner.cpp", "cpp/fix_lb_spinner.h", "cpp/driver.cpp", "cpp/compat/fmt/format.h"]
    {
        println!("cargo:rerun-if-changed={f}");
    }
    println!("cargo:rerun-if-env-changed=LAMMPS_INCLUDE_DIR");
}
