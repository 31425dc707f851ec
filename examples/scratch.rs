use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{Collision, Grid, LbFluid, ZBoundary};
use lbspinner::params::{SolidOperator, Weighting};
use lbspinner::psm::LatticeSphere;
fn main() {
  for op in [SolidOperator::Superposition] { for weighting in [Weighting::NobleTorczynski, Weighting::SolidFraction] {
  for tau in [0.68, 0.8, 1.0] {
  for d in [4usize, 8] {
    let l = 4*d;
    let c = Collision { tau, body_force: [0.0;3], solid: op, weighting };
    let mut fl = LbFluid::new(Grid::single([l, l, l], ZBoundary::Periodic), c);
    let cc = l as f64/2.0; let a = d as f64/2.0;
    let w = 2e-3/a;
    let s = LatticeSphere { centre: [cc, cc, cc], radius: a, velocity: [0.0; 3], omega: [0.0, 0.0, w] };
    fl.map(&[s]);
    fl.equilibrate_solid_nodes();
    let mut t = LocalTransport;
    for _ in 0..(3000*d/4) { fl.step(&mut t).unwrap(); }
    let m = fl.sphere_momentum(&[s.centre])[0];
    let nu = (tau-0.5)/3.0;
    let phi = std::f64::consts::PI / 6.0 * 0.25f64.powi(3);
    let expect = -8.0 * std::f64::consts::PI * nu * a.powi(3) * w / (1.0 - phi - 1.95708 * phi.powf(10.0 / 3.0));
    println!("{op:?} {weighting:?} tau {tau} d {d}: T/T_Hofmann = {:.4}", m.torque[2]/expect);
  }}}}
}
