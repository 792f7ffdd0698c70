//! ISO 6358 flow-rate characteristic of a pneumatic restriction (thesis Eqs. 2.19, 2.35–2.36;
//! docs/standards.md#iso6358), bidirectional, with a C¹ laminar region near zero pressure
//! difference.
//!
//! q = C ρ_ref p₁ √(T_ref/T₁) ψ(p₂/p₁) with ψ = 1 when p₂/p₁ ≤ b (choked) and
//! ψ = [1 − ((p₂/p₁ − b)/(1 − b))²]^m above (m = ½ in the 1989 form used by the thesis,
//! the "subsonic index" of ISO 6358-1:2013). Near p₂/p₁ = 1 the subsonic branch has an infinite
//! slope; above the laminar ratio β_lam it is replaced by the odd cubic a·x + c·x³ in
//! x = 1 − p₂/p₁, matched in value and slope at β_lam (after the laminar branch of Simscape's
//! ISO 6358 orifice, made C¹ here).

/// Reference density ρ_ref of ISO 8778 standard reference atmosphere [kg/m³].
pub const ISO8778_DENSITY_KG_PER_M3: f64 = 1.185;
/// Reference temperature T_ref [K] (thesis §2.5.1).
pub const REFERENCE_TEMPERATURE_K: f64 = 293.15;

/// Parameters of an ISO 6358 restriction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iso6358 {
    /// Sonic conductance C [m³/(s·Pa)] (catalogues: 1 dm³/(s·bar) = 1e-8 m³/(s·Pa)).
    pub conductance_m3_per_s_pa: f64,
    /// Critical pressure ratio b [-], 0 < b < 1.
    pub critical_ratio: f64,
    /// Subsonic index m [-] (0.5 reproduces Eqs. 2.35–2.36).
    pub subsonic_index: f64,
    /// Pressure ratio β_lam above which the laminar cubic replaces the subsonic branch, b < β_lam < 1.
    pub laminar_ratio: f64,
    /// Reference density ρ_ref [kg/m³].
    pub reference_density_kg_per_m3: f64,
    /// Reference temperature T_ref [K].
    pub reference_temperature_k: f64,
}

impl Iso6358 {
    /// A restriction of sonic conductance `c` and critical ratio `b`, with m = ½, β_lam = 0.999
    /// and ISO 8778 reference conditions.
    pub fn new(conductance_m3_per_s_pa: f64, critical_ratio: f64) -> Self {
        Self {
            conductance_m3_per_s_pa,
            critical_ratio,
            subsonic_index: 0.5,
            laminar_ratio: 0.999,
            reference_density_kg_per_m3: ISO8778_DENSITY_KG_PER_M3,
            reference_temperature_k: REFERENCE_TEMPERATURE_K,
        }
    }

    /// Flow function ψ(x) of x = 1 − p₂/p₁ ∈ [0, 1] and dψ/dx.
    pub fn psi(&self, x: f64) -> (f64, f64) {
        let b = self.critical_ratio;
        if x >= 1.0 - b {
            return (1.0, 0.0);
        }
        let xl = 1.0 - self.laminar_ratio;
        if x >= xl {
            return self.psi_subsonic(x);
        }
        let (pl, dl) = self.psi_subsonic(xl);
        let c = (dl - pl / xl) / (2.0 * xl * xl);
        let a = pl / xl - c * xl * xl;
        (a * x + c * x * x * x, a + 3.0 * c * x * x)
    }

    fn psi_subsonic(&self, x: f64) -> (f64, f64) {
        let b = self.critical_ratio;
        let m = self.subsonic_index;
        let u = x / (1.0 - b);
        let base = u * (2.0 - u);
        let v = base.powf(m);
        let dv = m * base.powf(m - 1.0) * (2.0 - 2.0 * u) / (1.0 - b);
        (v, dv)
    }

    /// Choked mass flow C ρ_ref p₁ √(T_ref/T₁) [kg/s] at upstream p₁ [Pa], T₁ [K].
    pub fn choked_flow(&self, p1_pa: f64, t1_k: f64) -> f64 {
        self.conductance_m3_per_s_pa
            * self.reference_density_kg_per_m3
            * p1_pa
            * (self.reference_temperature_k / t1_k).sqrt()
    }

    /// Mass flow from a to b [kg/s] (negative when b is upstream), scaled by `opening` ∈ [0, ∞)
    /// multiplying the conductance (valve characteristics).
    pub fn mass_flow(&self, opening: f64, pa: f64, ta: f64, pb: f64, tb: f64) -> f64 {
        if pa >= pb {
            let x = (pa - pb) / pa;
            opening * self.choked_flow(pa, ta) * self.psi(x).0
        } else {
            let x = (pb - pa) / pb;
            -opening * self.choked_flow(pb, tb) * self.psi(x).0
        }
    }

    /// Effective area A = C ρ_ref √(s R T_ref), s = 1/(1 − b) (Eq. 2.37) [m²].
    pub fn effective_area_m2(&self, gas_constant_j_per_kg_k: f64) -> f64 {
        let s = 1.0 / (1.0 - self.critical_ratio);
        self.conductance_m3_per_s_pa
            * self.reference_density_kg_per_m3
            * (s * gas_constant_j_per_kg_k * self.reference_temperature_k).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/standards.md#iso6358: C = 1e-8 m³/(s·Pa), 7 bar abs, 293.15 K, choked: 8.3 g/s.
    #[test]
    fn choked_flow_8_3_grams_per_second() {
        let o = Iso6358::new(1e-8, 0.53);
        let q = o.mass_flow(1.0, 7e5, 293.15, 1e5, 293.15);
        assert!((q - 8.295e-3).abs() < 1e-6, "q = {q}");
        assert!((q - 8.3e-3).abs() < 0.01 * 8.3e-3);
        // Choked: independent of the downstream pressure below b.
        let q2 = o.mass_flow(1.0, 7e5, 293.15, 3e5, 293.15);
        assert_eq!(q, q2);
    }

    /// Continuity of value and slope at p₂/p₁ = b (Eqs. 2.35–2.36) and at β_lam; ψ → 0 at p₂ = p₁.
    #[test]
    fn continuity_at_b_and_laminar_ratio() {
        let o = Iso6358::new(1e-8, 0.53);
        let xb = 1.0 - 0.53;
        let e = 1e-10;
        let (lo, dlo) = o.psi(xb - e);
        let (hi, dhi) = o.psi(xb + e);
        assert!((lo - hi).abs() < 1e-9);
        assert!((dlo - dhi).abs() < 1e-4);
        let xl = 1.0 - o.laminar_ratio;
        let (l1, d1) = o.psi(xl - e);
        let (l2, d2) = o.psi(xl + e);
        assert!((l1 - l2).abs() < 3.0 * d2 * e);
        assert!((d1 - d2).abs() < 1e-3 * d2);
        assert_eq!(o.psi(0.0).0, 0.0);
        // Monotone over the whole range.
        let mut prev = 0.0;
        for k in 1..=10_000 {
            let v = o.psi(k as f64 / 10_000.0).0;
            assert!(v >= prev);
            prev = v;
        }
        // Derivative against finite differences in the subsonic branch.
        let x = 0.2;
        let fd = (o.psi(x + 1e-7).0 - o.psi(x - 1e-7).0) / 2e-7;
        assert!((o.psi(x).1 - fd).abs() < 1e-5);
    }

    /// Antisymmetric in the ports and continuous through zero.
    #[test]
    fn bidirectional() {
        let o = Iso6358::new(370e-9, 0.53);
        let q1 = o.mass_flow(1.0, 4.1e5, 300.0, 4.0e5, 290.0);
        let q2 = o.mass_flow(1.0, 4.0e5, 290.0, 4.1e5, 300.0);
        assert!((q1 + q2).abs() < 1e-15);
        assert!(o.mass_flow(1.0, 4e5, 293.0, 4e5, 293.0).abs() < 1e-300);
        let tiny = o.mass_flow(1.0, 4e5 + 1e-3, 293.0, 4e5, 293.0);
        assert!(tiny > 0.0 && tiny < 1e-7);
    }

    /// Fig. 2.21 caption and Eq. 2.37: C = 1e-7, b = 0.53 gives an 8 mm effective diameter
    /// (reference density of the thesis: 1 bar, 293.15 K).
    #[test]
    fn effective_diameter_fig_2_21() {
        let mut o = Iso6358::new(1e-7, 0.53);
        o.reference_density_kg_per_m3 = 1e5 / (287.1 * 293.15);
        let a = o.effective_area_m2(287.1);
        let d = (4.0 * a / std::f64::consts::PI).sqrt();
        assert!((d - 0.008).abs() < 1e-4, "d = {d}");
    }
}
