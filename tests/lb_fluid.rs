//! Plain lattice-Boltzmann checks against exact solutions (lattice units): mass conservation,
//! Poiseuille and Couette flow between the walls, and the decay of a shear wave.

mod workload;
use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{total_mass, velocity_field, Collision, LbFluid};
use lbspinner::lattice::{Grid, ZBoundary};
use lbspinner::psm::LatticeSphere;
use lbspinner::psm::{SolidOperator, Weighting};

fn collision(tau: f64, body_force: [f64; 3]) -> Collision {
    Collision { tau, body_force, solid: SolidOperator::Superposition, weighting: Weighting::NobleTorczynski }
}

fn walls(top: [f64; 2]) -> ZBoundary {
    ZBoundary::Walls { top_velocity: top }
}

/// Run to a steady state: stop when the largest velocity change over `check` steps is below
/// `tol` (relative to the largest speed), or after `max_steps`.
fn run_steady(fluid: &mut LbFluid, check: usize, max_steps: usize, tol: f64) {
    let mut t = LocalTransport;
    let mut last = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
    for _ in 0..max_steps / check {
        for _ in 0..check {
            fluid.step(&mut t).unwrap();
        }
        let now = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
        let scale = now.iter().map(|(_, u)| u[0].abs().max(u[1].abs())).fold(1e-300, f64::max);
        let change = now
            .iter()
            .zip(&last)
            .map(|(a, b)| (a.1[0] - b.1[0]).abs().max((a.1[1] - b.1[1]).abs()))
            .fold(0.0, f64::max);
        last = now;
        if change < tol * scale {
            return;
        }
    }
    panic!("no steady state within {max_steps} steps");
}

/// u_x(z) of the first column, z = 0..nz.
fn profile(fluid: &LbFluid) -> Vec<f64> {
    let field = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
    let per_plane = fluid.grid.n[0] * fluid.grid.n[1];
    (0..fluid.grid.n[2]).map(|z| field[z * per_plane].1[0]).collect()
}

#[test]
fn mass_is_conserved_with_walls_and_moving_spheres() {
    let grid = Grid::single([24, 20, 12], walls([0.01, 0.0]));
    for solid in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
        let mut c = collision(0.68, [0.0; 3]);
        c.solid = solid;
        let mut fluid = LbFluid::new(grid.clone(), c);
        let m0 = total_mass(&fluid.grid, &fluid.f);
        let mut t = LocalTransport;
        for step in 0..300 {
            // two spinning, moving spheres crossing the periodic x boundary
            let shift = 0.05 * step as f64;
            let spheres = [
                LatticeSphere {
                    centre: [(20.0 + shift) % 24.0, 6.0, 2.0],
                    radius: 2.0,
                    velocity: [0.05, 0.0, 0.0],
                    omega: [0.0, 0.0, -0.01],
                },
                LatticeSphere { centre: [8.0, 13.5, 2.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.0, 0.01] },
            ];
            fluid.map(&spheres);
            fluid.step(&mut t).unwrap();
        }
        let m1 = total_mass(&fluid.grid, &fluid.f);
        assert!(((m1 - m0) / m0).abs() < 1e-13, "{solid:?}: mass {m0} -> {m1}");
        // and the spheres did stir the fluid
        let moving = velocity_field(&fluid.grid, &fluid.f, &fluid.collision).iter().any(|(_, u)| u[1].abs() > 1e-4);
        assert!(moving);
    }
}

/// Poiseuille flow u(z) = g z (h - z) / (2 nu), z measured from the bottom wall. With BGK,
/// half-way bounce-back and Guo's forcing the lattice profile is that parabola shifted by a
/// uniform slip, g (16 (tau - 1/2)^2 - 3) / (24 nu) in lattice units (zero at tau = 1/2 +
/// sqrt(3)/4): measured to within 1.4e-10 of u_max at tau 0.68 (the steady-state criterion),
/// asserted to 1e-9.
#[test]
fn poiseuille_between_the_walls() {
    let h = 16usize;
    let g = 1e-6;
    for tau in [0.5 + 3f64.sqrt() / 4.0, 0.68, 1.2] {
        let nu = (tau - 0.5) / 3.0;
        let mut fluid = LbFluid::new(Grid::single([2, 2, h], walls([0.0; 2])), collision(tau, [g, 0.0, 0.0]));
        run_steady(&mut fluid, 200, 200_000, 1e-10);
        let u_max = g * (h * h) as f64 / (8.0 * nu);
        let slip = g * (16.0 * (tau - 0.5).powi(2) - 3.0) / (24.0 * nu);
        for (k, u) in profile(&fluid).iter().enumerate() {
            let z = k as f64 + 0.5;
            let exact = g * z * (h as f64 - z) / (2.0 * nu) + slip;
            assert!((u - exact).abs() < 1e-9 * u_max, "tau {tau}, z {z}: {u} vs {exact} (slip {slip})");
        }
    }
}

/// Couette flow: a top wall moving at U gives u(z) = U z / h, exact at steady state.
#[test]
fn couette_profile_is_linear() {
    let (h, u_top) = (12usize, 0.02);
    let mut fluid = LbFluid::new(Grid::single([2, 2, h], walls([u_top, 0.0])), collision(0.9, [0.0; 3]));
    run_steady(&mut fluid, 200, 200_000, 1e-12);
    for (k, u) in profile(&fluid).iter().enumerate() {
        let exact = u_top * (k as f64 + 0.5) / h as f64;
        assert!((u - exact).abs() < 1e-9, "z {}: {u} vs {exact}", k as f64 + 0.5);
    }
}

/// A shear wave u_x = U sin(2 pi y / L) decays as exp(-nu k^2 t): the measured viscosity is the
/// input (tau - 1/2)/3 to 1%.
#[test]
fn shear_wave_decay_gives_the_viscosity() {
    let l = 32usize;
    for tau in [0.68, 1.0] {
        let grid = Grid::single([2, l, 2], ZBoundary::Periodic);
        let mut fluid = LbFluid::new(grid.clone(), collision(tau, [0.0; 3]));
        let k = 2.0 * std::f64::consts::PI / l as f64;
        for (x, y, z, n) in grid.interior() {
            let _ = (x, z);
            let yy = grid.position(x, y, z)[1];
            fluid.f.set_equilibrium(n, 1.0, [1e-3 * (k * yy).sin(), 0.0, 0.0]);
        }
        let amplitude = |fluid: &LbFluid| {
            let field = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
            // project u_x on sin(k y) over the first column of y
            let mut a = 0.0;
            for (idx, (x, y, z, _)) in fluid.grid.interior().enumerate() {
                if x == 1 && z == 0 {
                    a += field[idx].1[0] * (k * fluid.grid.position(x, y, z)[1]).sin();
                }
            }
            2.0 * a / l as f64
        };
        let mut t = LocalTransport;
        for _ in 0..100 {
            fluid.step(&mut t).unwrap();
        }
        let a0 = amplitude(&fluid);
        let steps = 400;
        for _ in 0..steps {
            fluid.step(&mut t).unwrap();
        }
        let a1 = amplitude(&fluid);
        let nu_measured = (a0 / a1).ln() / (k * k * steps as f64);
        let nu = (tau - 0.5) / 3.0;
        assert!((nu_measured - nu).abs() < 0.01 * nu, "tau {tau}: nu {nu_measured} vs {nu}");
    }
}

/// The sweep, the mapping and the momentum sums give bitwise the same fluid and loads on any
/// number of threads (each node, each sphere is computed by one thread, in a fixed order).
#[cfg(feature = "parallel")]
#[test]
fn threads_do_not_change_the_results() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let grid = Grid::single([24, 20, 12], walls([0.0, 0.0]));
            let mut fluid = LbFluid::new(grid, collision(0.68, [0.0; 3]));
            let spheres = [
                LatticeSphere {
                    centre: [6.0, 6.0, 2.0],
                    radius: 2.0,
                    velocity: [0.01, 0.0, 0.0],
                    omega: [0.0, 0.0, -0.01],
                },
                LatticeSphere { centre: [10.1, 6.5, 2.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.0, 0.01] },
            ];
            let mut t = LocalTransport;
            for _ in 0..50 {
                fluid.map(&spheres);
                fluid.step(&mut t).unwrap();
            }
            let loads = fluid.sphere_momentum();
            (fluid.f.data.clone(), loads)
        })
    };
    let (f1, l1) = run(1);
    let (f2, l2) = run(2);
    assert!(f1 == f2, "populations differ between 1 and 2 threads");
    assert_eq!(l1, l2);
    assert!(l1[0].torque[2] != 0.0);
}

/// The row kernel (every fix run: walls, no forcing) gives bitwise the populations and the
/// momentum exchange of the node-by-node sweep, with spinning, moving spheres and a moving top
/// wall (or periodic z), from a disturbed state: on every instruction set this CPU has, with and without
/// streaming stores, in both storage precisions. The rows are long enough for whole chunks.
#[test]
fn the_row_kernel_equals_the_node_by_node_sweep_bitwise() {
    use lbspinner::fluid::{stream_collide_with, Isa, RowKernel};
    use lbspinner::lattice::{Arithmetic, Precision, Q};
    use lbspinner::psm::{map_spheres, MomentumExchange, SolidField};
    let spheres = [
        LatticeSphere { centre: [4.3, 5.1, 2.0], radius: 2.0, velocity: [0.01, 0.0, 0.0], omega: [0.0, 0.0, -0.004] },
        LatticeSphere {
            centre: [8.2, 6.0, 2.1],
            radius: 2.0,
            velocity: [0.0, -0.005, 0.0],
            omega: [0.001, 0.0, 0.003],
        },
        LatticeSphere { centre: [150.5, 12.9, 9.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.002, 0.0] },
        LatticeSphere { centre: [70.0, 3.0, 6.0], radius: 2.0, velocity: [0.003; 3], omega: [0.0, 0.0, 0.002] },
        // sharing nodes with the one before, inside a chunk whose other blocks go straight out
        LatticeSphere { centre: [73.9, 3.3, 6.2], radius: 2.0, velocity: [-0.002, 0.0, 0.0], omega: [0.0, 0.001, 0.0] },
    ];
    let mut checked = 0;
    for (boundary, precision) in [
        (walls([0.01, -0.004]), Precision::Double),
        (walls([0.01, -0.004]), Precision::Single),
        (ZBoundary::Periodic, Precision::Double),
    ] {
        let grid = Grid::single([151, 14, 12], boundary);
        for solid in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
            let mut c = collision(0.68, [0.0; 3]);
            c.solid = solid;
            c.weighting = Weighting::SolidFraction;
            let mut fluid = LbFluid::with_precision(grid.clone(), c, precision);
            let mut t = LocalTransport;
            for _ in 0..20 {
                fluid.map(&spheres);
                fluid.step(&mut t).unwrap();
            }
            // one more sweep each way from the same (halo-filled) state
            lbspinner::decomposition::exchange_halo(&fluid.grid, &mut fluid.f, &mut t).unwrap();
            let mut mapped = SolidField::empty(grid.n_nodes());
            map_spheres(&grid, &spheres, &mut mapped);
            // the same covers added node by node from the last: stored against node order
            let mut added = SolidField::empty(grid.n_nodes());
            for n in (0..grid.n_nodes()).rev() {
                if let Some(cover) = mapped.cover_of(n).map(|c| mapped.covers()[c]) {
                    (0..cover.count).for_each(|k| added.add(n, cover.sphere[k], cover.eps[k]));
                }
            }
            added.set_spheres(mapped.spheres());
            for solids in [&mapped, &added] {
                let mut nodes = fluid.f.clone();
                let mut ex_nodes = MomentumExchange::default();
                assert!(stream_collide_with(None, &grid, &c, &fluid.f, &mut nodes, solids, &mut ex_nodes).is_none());
                for isa in Isa::available() {
                    for (streaming, prefetch) in [(false, false), (true, false), (true, true)] {
                        let kernel = RowKernel { isa, streaming, prefetch, arithmetic: Arithmetic::Double };
                        let mut rows = fluid.f.clone();
                        let mut ex_rows = MomentumExchange::default();
                        let sweep =
                            stream_collide_with(Some(kernel), &grid, &c, &fluid.f, &mut rows, solids, &mut ex_rows);
                        assert!(sweep.is_none());
                        for (_, _, _, n) in grid.interior() {
                            for i in 0..Q {
                                assert_eq!(
                                    rows.raw(i, n).to_bits(),
                                    nodes.raw(i, n).to_bits(),
                                    "{precision:?} {solid:?} {kernel:?}: node {n}, direction {i}"
                                );
                            }
                        }
                        assert_eq!(ex_rows, ex_nodes, "{precision:?} {solid:?} {kernel:?}: momentum exchange");
                        checked += 1;
                    }
                }
                assert!(!solids.covers().is_empty());
            }
        }
    }
    assert!(checked >= 24);
}

/// On a grid periodic along x on one rank each row of the sweep writes its own x halo, and the
/// next halo exchange skips x: the sweep's halo columns are the full exchange's, and the halo
/// the skipping exchange leaves is the full one's, to the bit; after the row kernel (with and
/// without streaming stores) and the node-by-node sweep, in both precisions, with spinning
/// spheres and a moving wall.
#[test]
fn the_sweeps_own_x_halo_is_the_exchanges() {
    use lbspinner::decomposition::exchange_halo;
    use lbspinner::fluid::{stream_collide_with, RowKernel};
    use lbspinner::lattice::{Precision, MINUS_X, PLUS_X, Q};
    use lbspinner::psm::MomentumExchange;
    // rows of 87 values (odd): their first nodes take every offset in a cache line, so that some
    // rows start a line and some end their last chunk at a line's end
    let grid = Grid::single([85, 9, 7], walls([0.01, -0.004]));
    let spheres = [
        LatticeSphere { centre: [1.2, 4.1, 3.0], radius: 2.0, velocity: [0.01, 0.0, 0.0], omega: [0.0, 0.0, -0.004] },
        LatticeSphere { centre: [83.5, 6.0, 3.5], radius: 2.0, velocity: [0.0, 0.004, 0.0], omega: [0.002, 0.0, 0.0] },
    ];
    for precision in [Precision::Double, Precision::Single] {
        let mut fluid = LbFluid::with_precision(grid.clone(), collision(0.68, [0.0; 3]), precision);
        let mut t = LocalTransport;
        for _ in 0..10 {
            fluid.map(&spheres);
            fluid.step(&mut t).unwrap();
        }
        exchange_halo(&grid, &mut fluid.f, &mut t).unwrap();
        // the kernel for these populations, and the paper-size one, whose chunks at a row's ends
        // stream their whole lines straight out and keep the halo's values apart
        let kernel = RowKernel::for_populations(fluid.f.bytes());
        let streaming = RowKernel { streaming: true, prefetch: true, ..kernel };
        for kernel in [None, Some(kernel), Some(streaming)] {
            let mut out = fluid.f.clone();
            let c = fluid.collision;
            stream_collide_with(kernel, &grid, &c, &fluid.f, &mut out, &fluid.solids, &mut MomentumExchange::default());
            let mut skipped = out.clone();
            exchange_halo(&grid, &mut skipped, &mut t).unwrap();
            // a write through `set_raw` (here of a value already there) asks for the full exchange
            let mut full = out.clone();
            full.set_raw(0, 0, full.raw(0, 0));
            exchange_halo(&grid, &mut full, &mut t).unwrap();
            let nx = grid.n[0];
            for z in 0..grid.n[2] {
                for y in 1..=grid.n[1] {
                    for k in 0..5 {
                        for (i, x) in [(PLUS_X[k], 0), (MINUS_X[k], nx + 1)] {
                            let n = grid.index(x, y, z);
                            assert_eq!(
                                out.raw(i, n).to_bits(),
                                full.raw(i, n).to_bits(),
                                "{precision:?} {kernel:?}: the sweep's halo at ({x}, {y}, {z}), direction {i}"
                            );
                        }
                    }
                }
            }
            for n in 0..grid.n_nodes() {
                for i in 0..Q {
                    assert_eq!(
                        skipped.raw(i, n).to_bits(),
                        full.raw(i, n).to_bits(),
                        "{precision:?} {kernel:?}: {n} {i}"
                    );
                }
            }
        }
    }
}

/// The loads the sweep sums onto the spheres, row by row, are what the fluid loses at the
/// covered nodes: over every interior node, the change of momentum in the collision (the
/// post-collision momentum less the streamed-in momentum) is minus the spheres' total force,
/// and its moment about the origin minus the spheres' total `X x F + T` (a periodic box, no
/// forcing: BGK conserves momentum at every node). Spheres overlapping and moving, the row
/// kernel.
#[test]
fn sphere_loads_are_the_momentum_the_fluid_loses() {
    use lbspinner::decomposition::exchange_halo;
    use lbspinner::lattice::C;
    let size = [40, 36, 8];
    let grid = Grid::single(size, ZBoundary::Periodic);
    let mut spheres = workload::random_monolayer(size[0], size[1], 2.0, 0.45, 11);
    for (k, s) in spheres.iter_mut().enumerate() {
        let a = k as f64;
        s.centre[2] = 3.7 + 0.1 * (a % 5.0);
        s.velocity = [1e-3 * (a % 3.0 - 1.0), 2e-3 * (a % 2.0 - 0.5), 5e-4];
        s.omega = [1e-3 * (a % 4.0 - 1.5), 0.0, 2e-3 * (a % 3.0 - 1.0)];
    }
    // two spheres overlapping: nodes of two entries
    spheres[1].centre = [spheres[0].centre[0] + 3.0, spheres[0].centre[1], spheres[0].centre[2]];
    let mut fluid = LbFluid::new(grid.clone(), collision(0.7, [0.0; 3]));
    let mut t = LocalTransport;
    for _ in 0..5 {
        fluid.map(&spheres);
        fluid.step(&mut t).unwrap();
    }
    fluid.map(&spheres);
    assert!(fluid.solids.covers().iter().any(|c| c.count > 1), "no shared node");
    let mut src = fluid.f.clone();
    exchange_halo(&grid, &mut src, &mut t).unwrap();
    fluid.step(&mut t).unwrap();
    let loads = fluid.sphere_momentum();
    assert_eq!(loads.len(), spheres.len());
    let cross =
        |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let (mut lost, mut lost_moment) = ([0.0; 3], [0.0; 3]);
    for (x, y, z, n) in grid.interior() {
        let mut delta = [0.0; 3];
        for (i, c) in C.iter().enumerate() {
            let from = grid.index(
                (x as i32 - c[0]) as usize,
                (y as i32 - c[1]) as usize,
                (z as i32 - c[2]).rem_euclid(size[2] as i32) as usize,
            );
            for d in 0..3 {
                delta[d] += c[d] as f64 * (fluid.f.get(i, n) - src.get(i, from));
            }
        }
        let moment = cross(grid.position(x, y, z), delta);
        for d in 0..3 {
            lost[d] -= delta[d];
            lost_moment[d] -= moment[d];
        }
    }
    let (mut force, mut moment, mut scale) = ([0.0; 3], [0.0; 3], 0.0f64);
    for (s, m) in spheres.iter().zip(&loads) {
        let about_origin = cross(s.centre, m.force);
        for d in 0..3 {
            force[d] += m.force[d];
            moment[d] += about_origin[d] + m.torque[d];
            scale = scale.max(m.force[d].abs()).max(m.torque[d].abs());
        }
    }
    assert!(scale > 1e-5, "the spheres feel no load: {scale}");
    for d in 0..3 {
        assert!((force[d] - lost[d]).abs() < 1e-10 * scale, "force {d}: {} vs {}", force[d], lost[d]);
        assert!((moment[d] - lost_moment[d]).abs() < 1e-8 * scale, "moment {d}: {} vs {}", moment[d], lost_moment[d]);
    }
}

/// In f32 arithmetic (`arithmetic single`) the row kernel gives bitwise the same populations and
/// momentum exchange on every instruction set this CPU has (16, 8 and 4 nodes per vector, and
/// one node at a row's end), with and without streaming stores, for spinning, moving spheres
/// sharing nodes, a moving top wall or periodic z, from a disturbed state; and stays within
/// f32's rounding of the f64 node-by-node sweep: each stored deviation f_i - w_i within
/// 2e-6 of the largest (measured 1.4e-7 and 1.8e-7, 2026-12-25), each load within 1e-5 of the
/// largest.
#[test]
fn the_f32_row_kernel_agrees_on_every_width_and_with_f64_to_its_rounding() {
    use lbspinner::fluid::{stream_collide_with, Isa, RowKernel};
    use lbspinner::lattice::{Arithmetic, Precision, Q};
    use lbspinner::psm::MomentumExchange;
    let spheres = [
        LatticeSphere { centre: [4.3, 5.1, 2.0], radius: 2.0, velocity: [0.01, 0.0, 0.0], omega: [0.0, 0.0, -0.004] },
        LatticeSphere { centre: [150.5, 12.9, 9.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.002, 0.0] },
        LatticeSphere { centre: [70.0, 3.0, 6.0], radius: 2.0, velocity: [0.003; 3], omega: [0.0, 0.0, 0.002] },
        LatticeSphere { centre: [73.9, 3.3, 6.2], radius: 2.0, velocity: [-0.002, 0.0, 0.0], omega: [0.0, 0.001, 0.0] },
    ];
    let widths = Isa::available();
    if widths.len() < 3 {
        eprintln!("the_f32_row_kernel_agrees_on_every_width...: only {widths:?} on this CPU; the other widths are not checked");
    }
    let mut checked = 0;
    for boundary in [walls([0.01, -0.004]), ZBoundary::Periodic] {
        let grid = Grid::single([151, 14, 12], boundary);
        let mut c = collision(0.68, [0.0; 3]);
        c.weighting = Weighting::SolidFraction;
        let mut fluid = LbFluid::with_precision(grid.clone(), c, Precision::Single);
        fluid.set_arithmetic(Arithmetic::Single).unwrap();
        let mut t = LocalTransport;
        for _ in 0..20 {
            fluid.map(&spheres);
            fluid.step(&mut t).unwrap();
        }
        lbspinner::decomposition::exchange_halo(&fluid.grid, &mut fluid.f, &mut t).unwrap();
        let mut nodes = fluid.f.clone();
        let mut ex_nodes = MomentumExchange::default();
        assert!(stream_collide_with(None, &grid, &c, &fluid.f, &mut nodes, &fluid.solids, &mut ex_nodes).is_none());
        let mut first: Option<(lbspinner::lattice::Populations, MomentumExchange)> = None;
        for &isa in &widths {
            for (streaming, prefetch) in [(false, false), (true, true)] {
                let kernel = RowKernel { isa, streaming, prefetch, arithmetic: Arithmetic::Single };
                let mut rows = fluid.f.clone();
                let mut ex_rows = MomentumExchange::default();
                let sweep =
                    stream_collide_with(Some(kernel), &grid, &c, &fluid.f, &mut rows, &fluid.solids, &mut ex_rows);
                assert!(sweep.is_none());
                match &first {
                    None => {
                        // against the f64 sweep: to f32's rounding
                        let mut largest = 0.0f64;
                        let mut worst = 0.0f64;
                        for (_, _, _, n) in grid.interior() {
                            for i in 0..Q {
                                largest = largest.max(nodes.raw(i, n).abs());
                                worst = worst.max((rows.raw(i, n) - nodes.raw(i, n)).abs());
                            }
                        }
                        println!("{boundary:?}: f32 against f64, largest deviation {largest:.3e}, worst difference {:.2e} of it", worst / largest);
                        assert!(largest > 1e-4 && worst < 2e-6 * largest, "{boundary:?}: {worst:.3e} of {largest:.3e}");
                        let load = |e: &MomentumExchange| -> Vec<f64> {
                            e.rows
                                .iter()
                                .flat_map(|r| r.0.iter().flat_map(|l| l.load.force.into_iter().chain(l.load.torque)))
                                .collect()
                        };
                        let (a, b) = (load(&ex_rows), load(&ex_nodes));
                        assert_eq!(a.len(), b.len(), "{boundary:?}: the same loads' entries");
                        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                        let off = a.iter().zip(&b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
                        assert!(scale > 0.0 && off < 1e-5 * scale, "{boundary:?}: loads {off:.3e} of {scale:.3e}");
                        first = Some((rows, ex_rows));
                    }
                    Some((f0, e0)) => {
                        for (_, _, _, n) in grid.interior() {
                            for i in 0..Q {
                                assert_eq!(
                                    rows.raw(i, n).to_bits(),
                                    f0.raw(i, n).to_bits(),
                                    "{kernel:?}: node {n}, direction {i}"
                                );
                            }
                        }
                        assert_eq!(&ex_rows, e0, "{kernel:?}: momentum exchange");
                        checked += 1;
                    }
                }
            }
        }
    }
    assert_eq!(checked, 2 * (2 * widths.len() - 1));
}

/// f32 arithmetic is refused where it would not be used throughout: double-precision storage,
/// the NEBB solid operator (its covered nodes collide one by one, in f64), a body force (the
/// sweep then goes node by node).
#[test]
fn f32_arithmetic_needs_single_storage_and_the_row_kernel() {
    use lbspinner::lattice::{Arithmetic, Precision};
    let grid = Grid::single([8, 8, 6], walls([0.0; 2]));
    let cases = [
        (Precision::Double, collision(0.7, [0.0; 3]), "needs precision single"),
        (
            Precision::Single,
            Collision { solid: SolidOperator::NonEquilibriumBounceBack, ..collision(0.7, [0.0; 3]) },
            "needs solid superposition",
        ),
        (Precision::Single, collision(0.7, [1e-6, 0.0, 0.0]), "has no body force"),
    ];
    for (precision, c, message) in cases {
        let mut fluid = LbFluid::with_precision(grid.clone(), c, precision);
        let err = fluid.set_arithmetic(Arithmetic::Single).unwrap_err().to_string();
        assert!(err.contains(message), "{err}");
        assert_eq!(fluid.arithmetic(), Arithmetic::Double);
        fluid.set_arithmetic(Arithmetic::Double).unwrap();
    }
    let mut fluid = LbFluid::with_precision(grid, collision(0.7, [0.0; 3]), Precision::Single);
    fluid.set_arithmetic(Arithmetic::Single).unwrap();
    assert_eq!(fluid.arithmetic(), Arithmetic::Single);
}
