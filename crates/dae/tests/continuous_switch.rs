//! `EventAction::ContinueSwitched`: a mode switch at which the switched term vanishes keeps
//! the BDF history, and the result stays within the tolerance of the exact solution.

use pneumetro_dae::*;

/// A valve on a lever: the lever x = sin t (x' = v, v' = −x), a zone open while x > x_e and,
/// while it is open, a flow m' = x − x_e into a volume (a dead-band edge with zero flow at
/// the edge, like the levelling valve of thesis Fig. 2.22). Per open interval
/// (asin x_e, π − asin x_e) the volume gains ∫ (sin t − x_e) dt.
struct DeadBandValve {
    kinds: Vec<VarKind>,
    pattern: Pattern,
    edge: f64,
    continuous: bool,
}

impl DeadBandValve {
    fn new(edge: f64, continuous: bool) -> Self {
        let mut b = PatternBuilder::new(3);
        for (r, c) in [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 2)] {
            b.add(r, c);
        }
        Self {
            kinds: vec![VarKind::Differential; 3],
            pattern: b.build(),
            edge,
            continuous,
        }
    }

    /// m at t = 2πk (k whole periods, starting closed at x = 0).
    fn exact_volume(&self, periods: usize) -> f64 {
        let a = self.edge.asin();
        let per_interval = 2.0 * a.cos() - self.edge * (std::f64::consts::PI - 2.0 * a);
        periods as f64 * per_interval
    }
}

impl Dae for DeadBandValve {
    type Workspace = bool;
    fn dim(&self) -> usize {
        3
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) -> bool {
        false
    }
    fn residual(
        &self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        open: &mut bool,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        r[0] = yp[0] - y[1];
        r[1] = yp[1] + y[0];
        // the flow law's smooth extension is evaluated while the zone is open
        r[2] = yp[2] - if *open { y[0] - self.edge } else { 0.0 };
        Ok(())
    }
    fn num_roots(&self) -> usize {
        1
    }
    fn roots(&self, _t: f64, y: &[f64], _yp: &[f64], _ws: &mut bool, g: &mut [f64]) {
        g[0] = y[0] - self.edge;
    }
    fn handle_event(
        &self,
        _t: f64,
        _y: &mut [f64],
        _yp: &mut [f64],
        fired: &[i8],
        open: &mut bool,
    ) -> Result<EventAction, EvalError> {
        *open = fired[0] > 0;
        Ok(if self.continuous {
            EventAction::ContinueSwitched
        } else {
            EventAction::Restart
        })
    }
}

fn run(continuous: bool) -> (f64, f64, SolverStats) {
    let model = DeadBandValve::new(0.5, continuous);
    let opts = SolverOptions::with_tolerances(1e-8, Tolerance::Scalar(1e-10));
    let mut s = Bdf::new(&model, opts).unwrap();
    s.init(0.0, &[0.0, 1.0, 0.0], &[1.0, 0.0, 0.0]).unwrap();
    let t_end = 4.0 * std::f64::consts::PI;
    s.solve_to(t_end).unwrap();
    (s.y()[2], model.exact_volume(2), s.stats())
}

/// Two periods: four zone edges, each located and switched without a restart; the volume is
/// the closed form 2·(2 cos(asin ½) − ½(π − 2 asin ½)) = 2(√3 − π/3) to 1e-6 (rtol 1e-8),
/// like the restarted run, which needs more steps for the same answer.
#[test]
fn continuous_switches_keep_history_and_accuracy() {
    let (m, exact, st) = run(true);
    let (m_restart, _, st_restart) = run(false);
    eprintln!(
        "ContinueSwitched: m = {m:.9} (exact {exact:.9}), {} steps; Restart: m = {m_restart:.9}, {} steps",
        st.steps, st_restart.steps
    );
    assert!((exact - 2.0 * (3f64.sqrt() - std::f64::consts::PI / 3.0)).abs() < 1e-12);
    assert!((m - exact).abs() < 1e-6, "{m} vs {exact}");
    assert!((m_restart - exact).abs() < 1e-6, "{m_restart} vs {exact}");
    assert_eq!(st.events, 4);
    assert_eq!(st.root_firings, vec![4]);
    assert_eq!(st.continuous_switches, 4);
    assert_eq!(st.restarts, 0);
    assert_eq!(st_restart.restarts, 4);
    assert_eq!(st_restart.continuous_switches, 0);
    assert_eq!(st_restart.event_ic_failures, 0);
    assert!(
        st.steps < st_restart.steps,
        "{} vs {} steps",
        st.steps,
        st_restart.steps
    );
    assert_eq!(model_root_names(), vec!["g[0]".to_string()]);
}

fn model_root_names() -> Vec<String> {
    DeadBandValve::new(0.5, true).root_names()
}
