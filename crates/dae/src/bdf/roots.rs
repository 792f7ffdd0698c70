//! Event location (IDA's rootfinding, after Hiebert & Shampine 1980): sign changes of
//! g_i(t, y, y') over each step are checked on the interpolant and refined by the Illinois-
//! weighted secant method to |t_hi − t_lo| ≤ 100·U·(|t_n| + |h|). The returned time is the end
//! of the final bracket, where g has already changed sign.

use super::{Bdf, Task, UROUND};
use crate::{Dae, SolverError};

/// State of the root finder (IDA's glo, ghi, grout, iroots, gactive, rootdir, tlo, thi).
pub(super) struct RootFinder {
    glo: Vec<f64>,
    ghi: Vec<f64>,
    grout: Vec<f64>,
    iroots: Vec<i8>,
    gactive: Vec<bool>,
    rootdir: Vec<i8>,
    tlo: f64,
    thi: f64,
    trout: f64,
    ttol: f64,
    irfnd: bool,
    /// A root located in the last step beyond the output time that ended the search (see
    /// `root_check_step`): returned when a later call reaches it.
    pending: Option<f64>,
}

impl RootFinder {
    pub(super) fn new(m: usize) -> Self {
        Self {
            glo: vec![0.0; m],
            ghi: vec![0.0; m],
            grout: vec![0.0; m],
            iroots: vec![0; m],
            gactive: vec![true; m],
            rootdir: vec![0; m],
            tlo: 0.0,
            thi: 0.0,
            trout: 0.0,
            ttol: 0.0,
            irfnd: false,
            pending: None,
        }
    }
    pub(super) fn len(&self) -> usize {
        self.glo.len()
    }
    pub(super) fn fired(&self) -> &[i8] {
        &self.iroots
    }
    pub(super) fn found_last(&self) -> bool {
        self.irfnd
    }
    /// Takes the pending root if `tout` reaches it (direction of `h`), or any pending root
    /// when `always`.
    pub(super) fn take_pending(&mut self, tout: f64, h: f64, always: bool) -> Option<f64> {
        let t = self.pending?;
        if always || (tout - t) * h >= 0.0 {
            self.pending = None;
            return Some(t);
        }
        None
    }
    pub(super) fn has_pending(&self) -> bool {
        self.pending.is_some()
    }
    /// Whether the search has already covered the step up to `tn`.
    pub(super) fn searched_to(&self, tn: f64) -> bool {
        self.tlo == tn
    }
    pub(super) fn clear_found(&mut self) {
        self.irfnd = false;
        self.pending = None;
        self.gactive.fill(true);
        self.iroots.fill(0);
    }
    pub(super) fn set_directions(&mut self, d: &[i8]) {
        for (r, v) in self.rootdir.iter_mut().zip(d) {
            *r = v.signum();
        }
    }
    pub(super) fn reset_directions(&mut self) {
        self.rootdir.fill(0);
    }
}

fn different_sign(a: f64, b: f64) -> bool {
    (a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0)
}

impl<D: Dae> Bdf<D> {
    /// g at (t, y, y') into one of the root finder's buffers: 0 = glo, 1 = ghi, 2 = grout.
    fn eval_g(&mut self, t: f64, which: u8, use_phi: bool) {
        self.stats.root_evals += 1;
        let started = std::time::Instant::now();
        let g = match which {
            0 => &mut self.roots.glo,
            1 => &mut self.roots.ghi,
            _ => &mut self.roots.grout,
        };
        if use_phi {
            let n = self.n;
            self.dae.roots(t, &self.phi[..n], &self.yp, &mut self.ws, g);
        } else {
            self.dae.roots(t, &self.yy, &self.yp, &mut self.ws, g);
        }
        self.profile.roots_s += started.elapsed().as_secs_f64();
    }

    /// IDARcheck1: g at t0; functions exactly zero there stay inactive until they move.
    pub(super) fn root_check_initial(&mut self) {
        let n = self.n;
        self.roots.iroots.fill(0);
        self.roots.tlo = self.tn;
        self.roots.ttol = (self.tn.abs() + self.hh.abs()) * UROUND * 100.0;
        // y' at t0: φ_1 still holds y'_0 here
        self.yp.copy_from_slice(&self.phi[n..2 * n]);
        self.eval_g(self.tn, 0, true);
        let mut zroot = false;
        for i in 0..self.roots.len() {
            if self.roots.glo[i] == 0.0 {
                zroot = true;
                self.roots.gactive[i] = false;
            }
        }
        if !zroot {
            return;
        }
        let hratio = (self.roots.ttol / self.hh.abs()).max(0.1);
        let smallh = hratio * self.hh;
        let tplus = self.roots.tlo + smallh;
        for i in 0..n {
            self.yy[i] = self.phi[i] + smallh * self.phi[n + i];
        }
        self.eval_g(tplus, 1, false);
        for i in 0..self.roots.len() {
            if !self.roots.gactive[i] && self.roots.ghi[i] != 0.0 {
                self.roots.gactive[i] = true;
                self.roots.glo[i] = self.roots.ghi[i];
            }
        }
    }

    /// IDARcheck2: after a root was returned, look at g at t_lo and just after it.
    pub(super) fn root_check_after_return(&mut self) -> Result<Option<f64>, SolverError> {
        if !self.roots.irfnd {
            return Ok(None);
        }
        let tlo = self.roots.tlo;
        let (mut y, mut yp) = (std::mem::take(&mut self.yy), std::mem::take(&mut self.yp));
        self.interpolate_unchecked(tlo, &mut y, &mut yp);
        self.yy = y;
        self.yp = yp;
        self.eval_g(tlo, 0, false);
        self.roots.iroots.fill(0);
        let mut zroot = false;
        for i in 0..self.roots.len() {
            if self.roots.gactive[i] && self.roots.glo[i] == 0.0 {
                zroot = true;
                self.roots.iroots[i] = 1;
            }
        }
        if !zroot {
            return Ok(None);
        }
        self.roots.ttol = (self.tn.abs() + self.hh.abs()) * UROUND * 100.0;
        let smallh = if self.hh > 0.0 {
            self.roots.ttol
        } else {
            -self.roots.ttol
        };
        let tplus = tlo + smallh;
        if (tplus - self.tn) * self.hh >= 0.0 {
            let hratio = smallh / self.hh;
            let n = self.n;
            for i in 0..n {
                self.yy[i] += hratio * self.phi[n + i];
            }
        } else {
            let (mut y, mut yp) = (std::mem::take(&mut self.yy), std::mem::take(&mut self.yp));
            self.interpolate_unchecked(tplus, &mut y, &mut yp);
            self.yy = y;
            self.yp = yp;
        }
        self.eval_g(tplus, 1, false);
        let mut zroot = false;
        for i in 0..self.roots.len() {
            if !self.roots.gactive[i] {
                continue;
            }
            if self.roots.ghi[i] == 0.0 {
                if self.roots.iroots[i] == 1 {
                    return Err(SolverError::CloseRoots { t: tlo, index: i });
                }
                zroot = true;
                self.roots.iroots[i] = 1;
            } else if self.roots.iroots[i] == 1 {
                self.roots.glo[i] = self.roots.ghi[i];
            }
        }
        if zroot {
            self.roots.irfnd = true;
            return Ok(Some(tlo));
        }
        Ok(None)
    }

    /// IDARcheck3: search (t_lo, t_n] of the last step for a root. IDA stops the search at
    /// t_out when the step passed it and searches the rest on the next call, which costs a
    /// root evaluation per output time; here the whole step is searched at once and a root
    /// beyond t_out is kept pending (returned by the call whose t_out reaches it), so dense
    /// outputs cost no root evaluations.
    pub(super) fn root_check_step(&mut self, task: Task) -> Result<Option<f64>, SolverError> {
        self.roots.thi = self.tn;
        let thi = self.roots.thi;
        let (mut y, mut yp) = (std::mem::take(&mut self.yy), std::mem::take(&mut self.yp));
        self.interpolate_unchecked(thi, &mut y, &mut yp);
        self.yy = y;
        self.yp = yp;
        self.eval_g(thi, 1, false);
        self.roots.ttol = (self.tn.abs() + self.hh.abs()) * UROUND * 100.0;
        let found = self.root_find();
        for i in 0..self.roots.len() {
            if !self.roots.gactive[i] && self.roots.grout[i] != 0.0 {
                self.roots.gactive[i] = true;
            }
        }
        self.roots.tlo = self.roots.trout;
        let (glo, grout) = (&mut self.roots.glo, &self.roots.grout);
        glo.copy_from_slice(grout);
        if !found {
            self.roots.irfnd = false;
            return Ok(None);
        }
        self.roots.irfnd = true;
        let trout = self.roots.trout;
        if let Task::Normal(tout) = task
            && (trout - tout) * self.hh > 0.0
        {
            self.roots.pending = Some(trout);
            return Ok(None);
        }
        Ok(Some(trout))
    }

    /// IDARootfind: Illinois-weighted secant on the function whose root comes first.
    fn root_find(&mut self) -> bool {
        let m = self.roots.len();
        let mut imax = 0usize;
        let mut maxfrac = 0.0;
        let mut zroot = false;
        let mut sgnchg = false;
        {
            let r = &self.roots;
            for i in 0..m {
                if !r.gactive[i] {
                    continue;
                }
                let dir_ok = (r.rootdir[i] as f64) * r.glo[i] <= 0.0;
                if r.ghi[i] == 0.0 {
                    if dir_ok {
                        zroot = true;
                    }
                } else if different_sign(r.glo[i], r.ghi[i]) && dir_ok {
                    let gfrac = (r.ghi[i] / (r.ghi[i] - r.glo[i])).abs();
                    if gfrac > maxfrac {
                        sgnchg = true;
                        maxfrac = gfrac;
                        imax = i;
                    }
                }
            }
        }
        if !sgnchg {
            self.roots.trout = self.roots.thi;
            let (grout, ghi) = (&mut self.roots.grout, &self.roots.ghi);
            grout.copy_from_slice(ghi);
            if !zroot {
                return false;
            }
            let r = &mut self.roots;
            for i in 0..m {
                r.iroots[i] = 0;
                if !r.gactive[i] {
                    continue;
                }
                if r.ghi[i] == 0.0 && (r.rootdir[i] as f64) * r.glo[i] <= 0.0 {
                    r.iroots[i] = if r.glo[i] > 0.0 { -1 } else { 1 };
                }
            }
            return true;
        }

        let mut alph = 1.0;
        let mut side = 0u8;
        let mut sideprev = 255u8;
        loop {
            let (tlo, thi, ttol) = (self.roots.tlo, self.roots.thi, self.roots.ttol);
            if (thi - tlo).abs() <= ttol {
                break;
            }
            if sideprev == side {
                alph = if side == 2 { alph * 2.0 } else { alph * 0.5 };
            } else {
                alph = 1.0;
            }
            let (gh, gl) = (self.roots.ghi[imax], self.roots.glo[imax]);
            let mut tmid = thi - (thi - tlo) * gh / (gh - alph * gl);
            if (tmid - tlo).abs() < 0.5 * ttol {
                let fracint = (thi - tlo).abs() / ttol;
                let fracsub = if fracint > 5.0 { 0.1 } else { 0.5 / fracint };
                tmid = tlo + fracsub * (thi - tlo);
            }
            if (thi - tmid).abs() < 0.5 * ttol {
                let fracint = (thi - tlo).abs() / ttol;
                let fracsub = if fracint > 5.0 { 0.1 } else { 0.5 / fracint };
                tmid = thi - fracsub * (thi - tlo);
            }
            let (mut y, mut yp) = (std::mem::take(&mut self.yy), std::mem::take(&mut self.yp));
            self.interpolate_unchecked(tmid, &mut y, &mut yp);
            self.yy = y;
            self.yp = yp;
            self.eval_g(tmid, 2, false);

            maxfrac = 0.0;
            zroot = false;
            sgnchg = false;
            sideprev = side;
            {
                let r = &self.roots;
                for i in 0..m {
                    if !r.gactive[i] {
                        continue;
                    }
                    let dir_ok = (r.rootdir[i] as f64) * r.glo[i] <= 0.0;
                    if r.grout[i] == 0.0 {
                        if dir_ok {
                            zroot = true;
                        }
                    } else if different_sign(r.glo[i], r.grout[i]) && dir_ok {
                        let gfrac = (r.grout[i] / (r.grout[i] - r.glo[i])).abs();
                        if gfrac > maxfrac {
                            sgnchg = true;
                            maxfrac = gfrac;
                            imax = i;
                        }
                    }
                }
            }
            let r = &mut self.roots;
            if sgnchg {
                r.thi = tmid;
                r.ghi.copy_from_slice(&r.grout);
                side = 1;
                if (r.thi - r.tlo).abs() <= r.ttol {
                    break;
                }
                continue;
            }
            if zroot {
                r.thi = tmid;
                r.ghi.copy_from_slice(&r.grout);
                break;
            }
            r.tlo = tmid;
            r.glo.copy_from_slice(&r.grout);
            side = 2;
            if (r.thi - r.tlo).abs() <= r.ttol {
                break;
            }
        }
        let r = &mut self.roots;
        r.trout = r.thi;
        for i in 0..m {
            r.grout[i] = r.ghi[i];
            r.iroots[i] = 0;
            if !r.gactive[i] {
                continue;
            }
            let dir_ok = (r.rootdir[i] as f64) * r.glo[i] <= 0.0;
            if dir_ok && (r.ghi[i] == 0.0 || different_sign(r.glo[i], r.ghi[i])) {
                r.iroots[i] = if r.glo[i] > 0.0 { -1 } else { 1 };
            }
        }
        true
    }
}
