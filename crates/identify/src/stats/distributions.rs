//! Distribution functions needed by the tests of fit: normal, χ², F (via the regularised
//! incomplete gamma and beta functions, evaluated by their series and continued fractions).

/// ln Γ(x), x > 0 (Lanczos approximation, g = 7, 9 terms; relative error < 1e-13).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// Regularised lower incomplete gamma P(a, x).
pub fn gamma_p(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x < a + 1.0 {
        // series
        let mut sum = 1.0 / a;
        let mut term = sum;
        let mut ap = a;
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (sum.ln() - x + a * x.ln() - ln_gamma(a)).exp()
    } else {
        1.0 - gamma_q_cf(a, x)
    }
}

/// Regularised upper incomplete gamma Q(a, x) = 1 − P(a, x).
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    if x < a + 1.0 {
        1.0 - gamma_p(a, x)
    } else {
        gamma_q_cf(a, x)
    }
}

/// Floor of |c| and |d| in the modified Lentz iteration (Press et al., Numerical Recipes
/// §5.2), so that neither divides by zero.
const LENTZ_TINY: f64 = 1e-300;

/// One term of the modified Lentz evaluation of a continued fraction
/// f = b₀ + a₁/(b₁ + a₂/(b₂ + …)): with the partial numerator `an` and denominator `bn`,
/// d ← 1/(bₙ + aₙ·d) and c ← bₙ + aₙ/c; returns the factor Δ = c·d by which the running
/// value of f is multiplied (|Δ − 1| small: converged).
fn lentz_term(an: f64, bn: f64, c: &mut f64, d: &mut f64) -> f64 {
    *d = an * *d + bn;
    if d.abs() < LENTZ_TINY {
        *d = LENTZ_TINY;
    }
    *c = bn + an / *c;
    if c.abs() < LENTZ_TINY {
        *c = LENTZ_TINY;
    }
    *d = 1.0 / *d;
    *d * *c
}

fn gamma_q_cf(a: f64, x: f64) -> f64 {
    // Modified Lentz evaluation of the continued fraction.
    let mut b = x + 1.0 - a;
    let mut c = 1.0 / LENTZ_TINY;
    let mut d = 1.0 / b;
    let mut h = d;
    for i in 1..10_000 {
        let an = -(i as f64) * (i as f64 - a);
        b += 2.0;
        let del = lentz_term(an, b, &mut c, &mut d);
        h *= del;
        if (del - 1.0).abs() < 1e-16 {
            break;
        }
    }
    (-x + a * x.ln() - ln_gamma(a)).exp() * h
}

/// Regularised incomplete beta I_x(a, b).
pub fn beta_inc(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let ln_front = ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln();
    if x < (a + 1.0) / (a + b + 2.0) {
        ln_front.exp() * beta_cf(a, b, x) / a
    } else {
        1.0 - ln_front.exp() * beta_cf(b, a, 1.0 - x) / b
    }
}

/// Continued fraction of the incomplete beta function (Numerical Recipes §6.4), by the
/// modified Lentz method: even and odd terms alternate.
fn beta_cf(a: f64, b: f64, x: f64) -> f64 {
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 - qab * x / qap;
    if d.abs() < LENTZ_TINY {
        d = LENTZ_TINY;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..10_000 {
        let m = m as f64;
        let m2 = 2.0 * m;
        let even = m * (b - m) * x / ((qam + m2) * (a + m2));
        h *= lentz_term(even, 1.0, &mut c, &mut d);
        let odd = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        let del = lentz_term(odd, 1.0, &mut c, &mut d);
        h *= del;
        if (del - 1.0).abs() < 1e-16 {
            break;
        }
    }
    h
}

/// Survival function of χ²(k): P(X > x).
pub fn chi2_sf(x: f64, k: f64) -> f64 {
    gamma_q(0.5 * k, 0.5 * x)
}

/// Survival function of F(d1, d2): P(X > x).
pub fn f_sf(x: f64, d1: f64, d2: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    beta_inc(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * x))
}

/// Standard normal CDF.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// Complementary error function (via the incomplete gamma function).
pub fn erfc(x: f64) -> f64 {
    if x >= 0.0 {
        gamma_q(0.5, x * x)
    } else {
        1.0 + gamma_p(0.5, x * x)
    }
}

/// Quantile of a monotone CDF by bisection on [lo, hi].
fn bisect(cdf: impl Fn(f64) -> f64, p: f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// Standard normal quantile.
pub fn normal_quantile(p: f64) -> f64 {
    bisect(normal_cdf, p, -40.0, 40.0)
}

/// Quantile of χ²(k).
pub fn chi2_quantile(p: f64, k: f64) -> f64 {
    let hi = k + 60.0 * (2.0 * k).sqrt() + 200.0;
    bisect(|x| 1.0 - chi2_sf(x, k), p, 0.0, hi)
}

/// Student-t quantile with `nu` degrees of freedom.
pub fn t_quantile(p: f64, nu: f64) -> f64 {
    // P(T <= t) = 1 - 0.5 I_{nu/(nu+t^2)}(nu/2, 1/2) for t > 0.
    let cdf = |t: f64| {
        let ib = beta_inc(0.5 * nu, 0.5, nu / (nu + t * t));
        if t >= 0.0 { 1.0 - 0.5 * ib } else { 0.5 * ib }
    };
    bisect(cdf, p, -1e4, 1e4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values from standard tables (Abramowitz & Stegun 26.2, 26.4, 26.6).
    #[test]
    fn tabulated_values() {
        assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-12);
        assert!((normal_cdf(1.959_963_985) - 0.975).abs() < 1e-9);
        assert!((normal_quantile(0.995) - 2.575_829).abs() < 1e-5);
        // χ²(1) 95 % = 3.841459; χ²(10) 99 % = 23.209251
        assert!((chi2_quantile(0.95, 1.0) - 3.841_459).abs() < 1e-5);
        assert!((chi2_quantile(0.99, 10.0) - 23.209_251).abs() < 1e-5);
        // F(2, 14) upper 5 % point = 3.738892
        assert!((f_sf(3.738_892, 2.0, 14.0) - 0.05).abs() < 1e-6);
        // t(10) 97.5 % = 2.228139
        assert!((t_quantile(0.975, 10.0) - 2.228_139).abs() < 1e-5);
        assert!((chi2_sf(2.0, 1.0) - 0.157_299).abs() < 1e-6);
    }
}
