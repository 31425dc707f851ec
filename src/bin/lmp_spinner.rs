//! `lmp_spinner`: Debian's LAMMPS with `fix lb/spinner` registered.
//!
//! Same command line as `lmp` (`-in`, `-var`, `-log`, `-screen`, `-echo`, ...), same behaviour
//! under `mpirun -np N`: MPI is started here (rsmpi), LAMMPS is opened on MPI_COMM_WORLD through
//! its C library interface, the fix style is inserted into the instance's style map, and the input
//! runs exactly as LAMMPS's `main` runs it.

use lbspinner::lammps_sys;
use mpi::raw::AsRaw;
use std::ffi::CString;
use std::os::raw::{c_char, c_int};

fn main() {
    let universe = match mpi::initialize() {
        Some(u) => u,
        None => {
            eprintln!("lmp_spinner: MPI could not be initialised");
            std::process::exit(1);
        }
    };
    let world = universe.world();

    let args: Vec<CString> =
        std::env::args().map(|a| CString::new(a).unwrap_or_else(|_| CString::new("?").unwrap())).collect();
    let mut argv: Vec<*mut c_char> = args.iter().map(|a| a.as_ptr() as *mut c_char).collect();
    argv.push(std::ptr::null_mut());

    // SAFETY: argv holds argc valid NUL-terminated strings that outlive the LAMMPS instance;
    // the communicator is MPI_COMM_WORLD of the initialised universe.
    let code = unsafe {
        let lmp = lammps_sys::lammps_open(args.len() as c_int, argv.as_mut_ptr(), world.as_raw(), std::ptr::null_mut());
        if lmp.is_null() {
            1
        } else {
            lammps_sys::lbspinner_register_fix(lmp);
            let code = lbspinner_run(lmp);
            if code == 0 {
                lammps_sys::lammps_close(lmp);
            }
            code
        }
    };
    if code != 0 {
        // LAMMPS has printed the error; leave MPI without tearing down a half-run instance.
        drop(universe);
        std::process::exit(code);
    }
    drop(universe);
}

unsafe fn lbspinner_run(lmp: *mut std::os::raw::c_void) -> i32 {
    lammps_sys::lbspinner_run_input(lmp) as i32
}
