//! Elementary rotations and Cardan (x-y-z, body-fixed) angles.

use super::{Mat3, Vec3};

/// Skew-symmetric matrix [v]× with [v]× w = v × w.
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Rotation by `a` rad about x.
pub fn rot_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Rotation by `a` rad about y.
pub fn rot_y(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Rotation by `a` rad about z.
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Cardan angles (α, β, γ) in the x-y'-z'' body-fixed sequence (SIMPACK's default joint
/// angles): parent_R_child = Rx(α) Ry(β) Rz(γ).
pub fn cardan_xyz(alpha: f64, beta: f64, gamma: f64) -> Mat3 {
    rot_x(alpha) * rot_y(beta) * rot_z(gamma)
}

/// Body-fixed rotation sequence of three axes (0 = x, 1 = y, 2 = z), adjacent axes distinct:
/// parent_R_child = R_i(a₁) R_j(a₂) R_k(a₃). The sequence is singular when the middle angle is
/// ±90° (for x-y-z: β = ±π/2), so put the axis that turns without bound (a wheelset's spin)
/// last, as in x-z-y.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RotationSequence(pub [usize; 3]);

impl RotationSequence {
    /// x-y-z (roll, pitch, yaw): SIMPACK's default Cardan angles.
    pub const XYZ: RotationSequence = RotationSequence([0, 1, 2]);
    /// x-z-y (roll, yaw, spin): for wheelsets, whose pitch angle grows without bound.
    pub const XZY: RotationSequence = RotationSequence([0, 2, 1]);

    /// Whether each axis index is 0..3 and consecutive axes differ.
    pub fn is_valid(&self) -> bool {
        let [i, j, k] = self.0;
        i < 3 && j < 3 && k < 3 && i != j && j != k
    }

    /// parent_R_child for the angles `a` (rad).
    pub fn rotation(&self, a: &Vec3) -> Mat3 {
        let [i, j, k] = self.0;
        rot_axis(i, a.x) * rot_axis(j, a.y) * rot_axis(k, a.z)
    }

    /// Matrix E(a) with ω = E ȧ, the relative angular velocity in child coordinates.
    pub fn rate_matrix(&self, a: &Vec3) -> Mat3 {
        let [i, j, k] = self.0;
        let rk_t = rot_axis(k, a.z).transpose();
        let rj_t = rot_axis(j, a.y).transpose();
        let c1 = rk_t * (rj_t * unit(i));
        let c2 = rk_t * unit(j);
        Mat3::from_columns(&[c1, c2, unit(k)])
    }

    /// Ė ȧ: the velocity-product part of the relative angular acceleration (child
    /// coordinates), with d/dt R_k(a)ᵀ = −ȧ [e_k]× R_k(a)ᵀ.
    pub fn rate_matrix_derivative(&self, a: &Vec3, ad: &Vec3) -> Vec3 {
        let [i, j, k] = self.0;
        let (ek, ej) = (unit(k), unit(j));
        let rk_t = rot_axis(k, a.z).transpose();
        let rj_t = rot_axis(j, a.y).transpose();
        let rj_ei = rj_t * unit(i);
        let c1 = rk_t * rj_ei;
        let c2 = rk_t * ej;
        let dc1 = -ek.cross(&c1) * ad.z - rk_t * ej.cross(&rj_ei) * ad.y;
        let dc2 = -ek.cross(&c2) * ad.z;
        dc1 * ad.x + dc2 * ad.y
    }
}

/// The three quantities a Cardan joint needs at angles `a` (rad) and rates `ad` (rad/s), from
/// one sine and cosine per angle: parent_R_child ([`RotationSequence::rotation`]), E(a)
/// ([`RotationSequence::rate_matrix`]) and Ė ȧ ([`RotationSequence::rate_matrix_derivative`]),
/// each the same bits as the separate call.
#[derive(Clone, Copy, Debug)]
pub struct CardanKinematics {
    /// parent_R_child.
    pub rotation: Mat3,
    /// E(a), ω = E ȧ in child coordinates.
    pub rate_matrix: Mat3,
    /// Ė ȧ, child coordinates, rad/s².
    pub rate_matrix_derivative: Vec3,
}

impl RotationSequence {
    /// [`CardanKinematics`] at angles `a` and rates `ad`.
    pub fn kinematics(&self, a: &Vec3, ad: &Vec3) -> CardanKinematics {
        let [i, j, k] = self.0;
        let (ri, rj, rk) = (rot_axis(i, a.x), rot_axis(j, a.y), rot_axis(k, a.z));
        let rotation = ri * rj * rk;
        let (ek, ej) = (unit(k), unit(j));
        let rk_t = rk.transpose();
        let rj_t = rj.transpose();
        let rj_ei = rj_t * unit(i);
        let c1 = rk_t * rj_ei;
        let c2 = rk_t * ej;
        let rate_matrix = Mat3::from_columns(&[c1, c2, ek]);
        let dc1 = -ek.cross(&c1) * ad.z - rk_t * ej.cross(&rj_ei) * ad.y;
        let dc2 = -ek.cross(&c2) * ad.z;
        CardanKinematics {
            rotation,
            rate_matrix,
            rate_matrix_derivative: dc1 * ad.x + dc2 * ad.y,
        }
    }
}

fn unit(axis: usize) -> Vec3 {
    let mut e = Vec3::zeros();
    e[axis] = 1.0;
    e
}

fn rot_axis(axis: usize, a: f64) -> Mat3 {
    match axis {
        0 => rot_x(a),
        1 => rot_y(a),
        _ => rot_z(a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shared-trigonometry path must give the separate calls' bits (the residual of the
    /// running car depends on it being the same arithmetic).
    #[test]
    fn cardan_kinematics_is_bitwise_the_separate_calls() {
        let angles = [
            Vec3::new(0.013, -0.27, 1.9),
            Vec3::new(-2.5, 0.0011, -0.4),
            Vec3::new(1e-9, 3.1, -7.3),
        ];
        let rates = [Vec3::new(0.3, -1.2, 45.0), Vec3::new(-0.01, 0.02, 0.0)];
        for seq in [
            RotationSequence::XYZ,
            RotationSequence::XZY,
            RotationSequence([2, 0, 1]),
        ] {
            for a in &angles {
                for ad in &rates {
                    let k = seq.kinematics(a, ad);
                    assert_eq!(k.rotation, seq.rotation(a));
                    assert_eq!(k.rate_matrix, seq.rate_matrix(a));
                    assert_eq!(k.rate_matrix_derivative, seq.rate_matrix_derivative(a, ad));
                }
            }
        }
    }
}
