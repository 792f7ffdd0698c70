//! A wheelset on its track: both sides' contact tables, the rigid equilibrium over lateral
//! displacement (rolling-radius difference, contact angles, roll and lift) and the EN 15302
//! equivalent conicity.

use super::conicity::{ConicityResult, equivalent_conicity};
use super::search::SideContactProblem;
use super::table::{ContactPoint, ContactTable, SideLookup, TableGrid};
use crate::WheelRailError;
use crate::profile::{RailProfile, WheelProfile};

/// Default virtual penetration (m): 0.02 mm, the order of the elastic approach of a tread
/// contact under 10 kN (CONTACT reports 0.016 mm for the Manchester benchmark at y = 0).
pub const DEFAULT_VIRTUAL_PENETRATION_M: f64 = 2e-5;

/// Elastic constants of wheel and rail (same material).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
}

impl Material {
    /// Steel, E = 210 GPa, ν = 0.30 (G = E/(2(1+ν)) = 80.8 GPa).
    pub fn steel() -> Self {
        Self {
            shear_modulus_pa: 210e9 / 2.6,
            poisson: 0.30,
        }
    }

    /// Contact modulus E* = G/(1 − ν) for two bodies of this material.
    pub fn e_star_pa(&self) -> f64 {
        self.shear_modulus_pa / (1.0 - self.poisson)
    }
}

/// What defines a wheelset's contact geometry.
#[derive(Clone, Debug)]
pub struct WheelsetGeometrySpec {
    /// Left wheel profile.
    pub wheel_left: WheelProfile,
    /// Right wheel profile.
    pub wheel_right: WheelProfile,
    /// Left rail profile (upright).
    pub rail_left: RailProfile,
    /// Right rail profile (upright).
    pub rail_right: RailProfile,
    /// Track gauge (m) measured `gauge_depth_m` below the rail top.
    pub gauge_m: f64,
    /// Depth of the gauge measuring point (m): 14 mm.
    pub gauge_depth_m: f64,
    /// Rail inclination (tan): 1/40.
    pub rail_inclination: f64,
    /// Distance between the flange back faces (m): 1.360 m.
    pub back_to_back_m: f64,
    /// Wheel and rail material.
    pub material: Material,
    /// Table grid.
    pub grid: TableGrid,
    /// Virtual penetration over which contact locations are averaged (m); see
    /// [`SideContactProblem::zone_contact`].
    pub virtual_penetration_m: f64,
}

impl WheelsetGeometrySpec {
    /// S1002 wheels of nominal radius `r0` on 60E1 rails inclined 1:40, gauge 1435 mm,
    /// back-to-back 1360 mm (the Manchester contact benchmark set-up,
    /// docs/wheel-rail.md#manchester-contact-benchmark).
    pub fn s1002_60e1(nominal_radius_m: f64) -> Self {
        let w = crate::profile::s1002(nominal_radius_m);
        let r = crate::profile::rail_60e1();
        Self {
            wheel_left: w.clone(),
            wheel_right: w,
            rail_left: r.clone(),
            rail_right: r,
            gauge_m: 1.435,
            gauge_depth_m: 0.014,
            rail_inclination: 1.0 / 40.0,
            back_to_back_m: 1.360,
            material: Material::steel(),
            grid: TableGrid::default(),
            virtual_penetration_m: DEFAULT_VIRTUAL_PENETRATION_M,
        }
    }
}

/// The rigid contact of a wheelset at one lateral position: both constraints satisfied.
#[derive(Clone, Copy, Debug)]
pub struct RigidContact {
    /// Lateral displacement of the wheelset relative to the track centre (m, + left).
    pub y_m: f64,
    /// Height of the wheelset centre above the rail-top plane (m).
    pub z_m: f64,
    /// Wheelset roll (rad, positive lifts the left wheel).
    pub roll_rad: f64,
    /// Left wheel contact (lowest zone, side frame).
    pub left: ContactPoint,
    /// Right wheel contact (lowest zone, side frame).
    pub right: ContactPoint,
    /// Full per-zone data, left.
    pub left_zones: SideLookup,
    /// Full per-zone data, right.
    pub right_zones: SideLookup,
}

impl RigidContact {
    /// Rolling-radius difference r_L − r_R (m).
    pub fn delta_r_m(&self) -> f64 {
        self.left.rolling_radius_m - self.right.rolling_radius_m
    }
}

/// Contact geometry of one wheelset on its track (immutable, shareable).
#[derive(Clone, Debug)]
pub struct WheelsetGeometry {
    left_problem: SideContactProblem,
    right_problem: SideContactProblem,
    left: ContactTable,
    right: ContactTable,
    gauge_m: f64,
    back_to_back_m: f64,
    material: Material,
}

impl WheelsetGeometry {
    /// Places the rails, sets the wheels on the axle and precomputes both tables.
    pub fn build(spec: &WheelsetGeometrySpec) -> Result<Self, WheelRailError> {
        if !(spec.back_to_back_m.is_finite()
            && spec.back_to_back_m > 0.5 * spec.gauge_m
            && spec.back_to_back_m < spec.gauge_m)
        {
            return Err(WheelRailError::invalid(
                "wheelset",
                "back_to_back_m",
                spec.back_to_back_m,
                "the flange backs must sit inside the gauge",
                format!("gauge/2 … gauge = {} m", spec.gauge_m),
            ));
        }
        let m = spec.material;
        if !(m.shear_modulus_pa > 1e9
            && m.shear_modulus_pa < 1e12
            && (0.0..0.5).contains(&m.poisson))
        {
            return Err(WheelRailError::invalid(
                "wheelset",
                "material",
                format!("G = {} Pa, ν = {}", m.shear_modulus_pa, m.poisson),
                "not an elastic solid",
                "1 GPa < G < 1000 GPa, 0 ≤ ν < 0.5",
            ));
        }
        let side = |wheel: &WheelProfile,
                    rail: &RailProfile|
         -> Result<SideContactProblem, WheelRailError> {
            Ok(SideContactProblem {
                wheel: wheel.clone(),
                rail: rail.place(spec.rail_inclination, spec.gauge_m, spec.gauge_depth_m)?,
                wheel_offset_m: 0.5 * spec.back_to_back_m - wheel.flange_back_s_m(),
                e_star_pa: m.e_star_pa(),
                poisson: m.poisson,
                virtual_penetration_m: spec.virtual_penetration_m.max(0.0),
            })
        };
        let left_problem = side(&spec.wheel_left, &spec.rail_left)?;
        let right_problem = side(&spec.wheel_right, &spec.rail_right)?;
        // symmetric wheelsets share one table; otherwise both sides are built in parallel
        let (left, right) = if left_problem == right_problem {
            let t = ContactTable::build(&left_problem, &spec.grid)?;
            (Ok(t.clone()), Ok(t))
        } else {
            std::thread::scope(|sc| {
                let h = sc.spawn(|| ContactTable::build(&right_problem, &spec.grid));
                let l = ContactTable::build(&left_problem, &spec.grid);
                (l, h.join().expect("table thread"))
            })
        };
        let (left, right) = (left?, right?);
        Ok(Self {
            left_problem,
            right_problem,
            left,
            right,
            gauge_m: spec.gauge_m,
            back_to_back_m: spec.back_to_back_m,
            material: m,
        })
    }

    /// Left contact table (side frame = track frame).
    pub fn left_table(&self) -> &ContactTable {
        &self.left
    }

    /// Right contact table (side frame = mirrored track frame).
    pub fn right_table(&self) -> &ContactTable {
        &self.right
    }

    /// The left side's contact problem (direct solution, no table).
    pub fn left_problem(&self) -> &SideContactProblem {
        &self.left_problem
    }

    /// The right side's contact problem.
    pub fn right_problem(&self) -> &SideContactProblem {
        &self.right_problem
    }

    /// Nominal rolling radius of the left wheel (m).
    pub fn nominal_radius_m(&self) -> f64 {
        self.left_problem.wheel.nominal_radius_m()
    }

    /// Gauge (m).
    pub fn gauge_m(&self) -> f64 {
        self.gauge_m
    }

    /// Back-to-back distance (m).
    pub fn back_to_back_m(&self) -> f64 {
        self.back_to_back_m
    }

    /// Material.
    pub fn material(&self) -> Material {
        self.material
    }

    /// Table lookups of both sides for a wheelset at lateral position `y` (track frame) and
    /// roll `roll`, with rails displaced laterally by `dy_left`, `dy_right` (m, + left).
    #[inline]
    pub fn lookup(
        &self,
        y: f64,
        roll: f64,
        dy_left: f64,
        dy_right: f64,
    ) -> (SideLookup, SideLookup) {
        (
            self.left.lookup(y - dy_left, roll),
            self.right.lookup(-(y - dy_right), -roll),
        )
    }

    /// Rigid equilibrium at lateral displacement `y` on perfect track: the roll at which both
    /// wheels touch (bisection on h_L(y, φ) − h_R(−y, −φ), which increases with φ).
    pub fn rigid_contact(&self, y: f64) -> RigidContact {
        self.rigid_contact_on(y, [0.0; 2], [0.0; 2])
    }

    /// Rigid equilibrium with rail offsets (lateral [left, right], vertical [left, right], m).
    pub fn rigid_contact_on(&self, y: f64, rail_dy: [f64; 2], rail_dz: [f64; 2]) -> RigidContact {
        let eval = |roll: f64| {
            let (l, r) = self.lookup(y, roll, rail_dy[0], rail_dy[1]);
            let hl = l.zone[l.lowest()].gap_m - rail_dz[0];
            let hr = r.zone[r.lowest()].gap_m - rail_dz[1];
            (hl - hr, l, r, hl)
        };
        let (lo, hi) = self.left.roll_range();
        let (mut a, mut b) = (lo, hi);
        for _ in 0..60 {
            let c = 0.5 * (a + b);
            if eval(c).0 > 0.0 {
                b = c;
            } else {
                a = c;
            }
        }
        let roll = 0.5 * (a + b);
        let (_, l, r, hl) = eval(roll);
        RigidContact {
            y_m: y,
            z_m: -hl,
            roll_rad: roll,
            left: l.zone[l.lowest()],
            right: r.zone[r.lowest()],
            left_zones: l,
            right_zones: r,
        }
    }

    /// Rolling-radius difference Δr(y) = r_L − r_R on y ∈ [−y_max, y_max] by `dy` (m).
    pub fn delta_r(&self, y_max: f64, dy: f64) -> Vec<(f64, f64)> {
        let n = (y_max / dy).round() as i64;
        (-n..=n)
            .map(|i| {
                let y = i as f64 * dy;
                (y, self.rigid_contact(y).delta_r_m())
            })
            .collect()
    }

    /// EN 15302 equivalent conicity (Annex B, Klingel integration) at amplitude `amplitude_m`,
    /// from Δr sampled every 0.1 mm.
    pub fn equivalent_conicity(&self, amplitude_m: f64) -> ConicityResult {
        let y_max =
            (amplitude_m + 2e-3).min(self.left.u_range().1.min(-self.right.u_range().0) - 1e-4);
        let dr = self.delta_r(y_max, 1e-4);
        let r0 = 0.5 * (self.nominal_radius_m() + self.right_problem.wheel.nominal_radius_m());
        let e = 2.0 * self.left_problem.wheel_offset_m;
        equivalent_conicity(&dr, amplitude_m, e, r0)
    }
}
