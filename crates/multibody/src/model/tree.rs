//! Building and validating the kinematic tree (bodies may be declared in any order).

use crate::model::{Body, BodyId, BodySpec, Joint, ModelError};
use crate::spatial::{Mat3, Pose, SpatialInertia};
use std::collections::HashMap;

/// Name of the inertial frame.
pub const GROUND: &str = "ground";

/// Collects body descriptions; [`TreeBuilder::build`] validates them and sorts them so that
/// every parent comes before its children (depth-first, declaration order among siblings).
#[derive(Clone, Debug, Default)]
pub struct TreeBuilder {
    specs: Vec<BodySpec>,
}

/// A validated kinematic tree in topological order. Body 0 is the ground.
#[derive(Clone, Debug)]
pub struct Tree {
    bodies: Vec<Body>,
    names: HashMap<String, BodyId>,
    nv: usize,
    dof_body: Vec<BodyId>,
}

impl TreeBuilder {
    /// An empty tree (only the ground).
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a body; checked by [`TreeBuilder::build`].
    pub fn add(&mut self, spec: BodySpec) -> &mut Self {
        self.specs.push(spec);
        self
    }

    /// Validates and compiles the tree.
    pub fn build(&self) -> Result<Tree, ModelError> {
        let mut index: HashMap<&str, usize> = HashMap::new();
        for (k, s) in self.specs.iter().enumerate() {
            if s.name.is_empty() {
                return Err(ModelError::EmptyName);
            }
            if s.name == GROUND || index.insert(s.name.as_str(), k).is_some() {
                return Err(ModelError::DuplicateBody {
                    name: s.name.clone(),
                });
            }
        }
        for s in &self.specs {
            check_body(s)?;
            if s.parent != GROUND && !index.contains_key(s.parent.as_str()) {
                return Err(ModelError::UnknownBody {
                    context: format!("body `{}`, field parent", s.name),
                    name: s.parent.clone(),
                });
            }
            if matches!(s.joint, Joint::Track { .. }) && s.parent != GROUND {
                return Err(ModelError::Invalid {
                    context: format!("body `{}`, field joint", s.name),
                    reason: "a track joint must have the ground as parent".into(),
                });
            }
        }
        // children lists in declaration order; a parent index of usize::MAX is the ground
        let parent_of = |s: &BodySpec| -> usize {
            if s.parent == GROUND {
                usize::MAX
            } else {
                index[s.parent.as_str()]
            }
        };
        let mut children: HashMap<usize, Vec<usize>> = HashMap::new();
        for (k, s) in self.specs.iter().enumerate() {
            children.entry(parent_of(s)).or_default().push(k);
        }
        // depth-first pre-order from the ground
        let mut order = Vec::with_capacity(self.specs.len());
        let mut stack: Vec<usize> = children.get(&usize::MAX).cloned().unwrap_or_default();
        stack.reverse();
        while let Some(k) = stack.pop() {
            order.push(k);
            if let Some(ch) = children.get(&k) {
                stack.extend(ch.iter().rev());
            }
        }
        if order.len() != self.specs.len() {
            let mut reached = vec![false; self.specs.len()];
            for &k in &order {
                reached[k] = true;
            }
            let start = (0..self.specs.len()).find(|&k| !reached[k]).unwrap_or(0);
            // walk parents until a body repeats: that body is on the cycle
            let mut seen = vec![false; self.specs.len()];
            let mut k = start;
            while !seen[k] {
                seen[k] = true;
                k = parent_of(&self.specs[k]);
            }
            let first = k;
            let mut cycle = vec![self.specs[first].name.clone()];
            k = parent_of(&self.specs[first]);
            while k != first {
                cycle.push(self.specs[k].name.clone());
                k = parent_of(&self.specs[k]);
            }
            return Err(ModelError::Cycle { bodies: cycle });
        }
        let mut bodies = vec![Body {
            name: GROUND.to_string(),
            parent: BodyId::GROUND,
            joint: Joint::Fixed,
            parent_m_joint: Pose::IDENTITY,
            inertia: SpatialInertia::ZERO,
            v_offset: 0,
            nv: 0,
        }];
        let mut names = HashMap::new();
        names.insert(GROUND.to_string(), BodyId::GROUND);
        let mut new_id = vec![0usize; self.specs.len()];
        let mut nv = 0;
        let mut dof_body = Vec::new();
        for (pos, &k) in order.iter().enumerate() {
            new_id[k] = pos + 1;
        }
        for &k in &order {
            let s = &self.specs[k];
            let parent = match parent_of(s) {
                usize::MAX => BodyId::GROUND,
                p => BodyId(new_id[p]),
            };
            let joint = normalised_joint(s.joint);
            let id = BodyId(bodies.len());
            let n = joint.nv();
            bodies.push(Body {
                name: s.name.clone(),
                parent,
                joint,
                parent_m_joint: s.parent_m_joint,
                inertia: SpatialInertia::from_com(s.mass_kg, s.com_m, s.inertia_kg_m2),
                v_offset: nv,
                nv: n,
            });
            names.insert(s.name.clone(), id);
            dof_body.extend(std::iter::repeat_n(id, n));
            nv += n;
        }
        Ok(Tree {
            bodies,
            names,
            nv,
            dof_body,
        })
    }
}

fn normalised_joint(j: Joint) -> Joint {
    match j {
        Joint::Revolute { axis } => Joint::Revolute {
            axis: axis.normalize(),
        },
        Joint::Prismatic { axis } => Joint::Prismatic {
            axis: axis.normalize(),
        },
        other => other,
    }
}

fn check_body(s: &BodySpec) -> Result<(), ModelError> {
    let ctx = || format!("body `{}`", s.name);
    if !(s.mass_kg.is_finite() && s.mass_kg >= 0.0) {
        return Err(ModelError::OutOfRange {
            context: ctx(),
            field: "mass_kg",
            value: s.mass_kg,
            allowed: "finite, ≥ 0",
        });
    }
    if !s.com_m.iter().all(|x| x.is_finite()) {
        return Err(ModelError::Invalid {
            context: ctx(),
            reason: "field com_m: non-finite component".into(),
        });
    }
    check_inertia(&s.name, s.mass_kg, &s.inertia_kg_m2)?;
    check_pose(&ctx(), "parent_m_joint", &s.parent_m_joint)?;
    match s.joint {
        Joint::Revolute { axis } | Joint::Prismatic { axis } => {
            let n = axis.norm();
            if !(n.is_finite() && n > 1e-12) {
                return Err(ModelError::OutOfRange {
                    context: ctx(),
                    field: "joint axis",
                    value: n,
                    allowed: "a non-zero finite vector",
                });
            }
        }
        Joint::Cardan { sequence } if !sequence.is_valid() => {
            return Err(ModelError::Invalid {
                context: ctx(),
                reason: format!(
                    "field joint: rotation sequence {:?} must use axes 0..2 with consecutive axes distinct",
                    sequence.0
                ),
            });
        }
        Joint::Track { offset_m } if !offset_m.is_finite() => {
            return Err(ModelError::OutOfRange {
                context: ctx(),
                field: "track offset_m",
                value: offset_m,
                allowed: "finite",
            });
        }
        _ => {}
    }
    Ok(())
}

/// Checks that `i` is a physical inertia tensor about the centre of mass: symmetric, positive
/// definite (zero for a massless frame) and satisfying the triangle inequality of the
/// principal moments.
fn check_inertia(name: &str, mass: f64, i: &Mat3) -> Result<(), ModelError> {
    let bad = |reason: String| ModelError::BadInertia {
        body: name.to_string(),
        reason,
    };
    if !i.iter().all(|x| x.is_finite()) {
        return Err(bad("non-finite component".into()));
    }
    let scale = i.amax().max(1e-300);
    if (i - i.transpose()).amax() > 1e-9 * scale {
        return Err(bad("the tensor is not symmetric".into()));
    }
    if mass == 0.0 {
        if i.amax() != 0.0 {
            return Err(bad(
                "a massless body (mass_kg = 0) must have a zero inertia tensor".into(),
            ));
        }
        return Ok(());
    }
    let eig = i.symmetric_eigenvalues();
    let (lo, hi) = (eig.min(), eig.max());
    if lo <= 0.0 {
        return Err(bad(format!(
            "not positive definite (smallest principal moment {lo:.6e} kg·m²; all must be > 0)"
        )));
    }
    let sum = eig.sum();
    if hi > sum - hi + 1e-9 * hi {
        return Err(bad(format!(
            "principal moments {:.6e}, {:.6e}, {:.6e} kg·m² violate the triangle inequality (no rigid body has them)",
            eig[0], eig[1], eig[2]
        )));
    }
    Ok(())
}

fn check_pose(ctx: &str, field: &'static str, p: &Pose) -> Result<(), ModelError> {
    let err = (p.rot.transpose() * p.rot - Mat3::identity()).amax();
    if err.is_nan()
        || err >= 1e-9
        || p.rot.determinant() < 0.0
        || !p.pos.iter().all(|x| x.is_finite())
    {
        return Err(ModelError::Invalid {
            context: ctx.to_string(),
            reason: format!(
                "field {field}: the rotation must be proper orthonormal and the position finite"
            ),
        });
    }
    Ok(())
}

impl Tree {
    /// Bodies in topological order (index 0 is the ground).
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }
    /// Body by id.
    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0]
    }
    /// Number of bodies including the ground.
    pub fn len(&self) -> usize {
        self.bodies.len()
    }
    /// Whether the tree holds only the ground.
    pub fn is_empty(&self) -> bool {
        self.bodies.len() == 1
    }
    /// Total number of coordinates (= velocities).
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// Id of the body named `name` (`ground` included).
    pub fn id(&self, name: &str) -> Option<BodyId> {
        self.names.get(name).copied()
    }
    /// Id of `name`, or an [`ModelError::UnknownBody`] naming `context`.
    pub fn resolve(&self, name: &str, context: &str) -> Result<BodyId, ModelError> {
        self.id(name).ok_or_else(|| ModelError::UnknownBody {
            context: context.to_string(),
            name: name.to_string(),
        })
    }
    /// Body that owns coordinate `k`.
    pub fn dof_body(&self, k: usize) -> BodyId {
        self.dof_body[k]
    }
    /// `body.coordinate` name of coordinate `k`.
    pub fn coordinate_name(&self, k: usize) -> String {
        let b = self.body(self.dof_body[k]);
        format!("{}.{}", b.name, b.joint.coordinate_name(k - b.v_offset))
    }
    /// Whether `a` is `b` or one of its ancestors.
    pub fn is_ancestor_or_self(&self, a: BodyId, b: BodyId) -> bool {
        let mut k = b;
        loop {
            if k == a {
                return true;
            }
            if k == BodyId::GROUND {
                return false;
            }
            k = self.bodies[k.0].parent;
        }
    }
    /// Per body, whether it is one of `bodies` or an ancestor of one of them: the bodies
    /// [`crate::forward_kinematics_of`] must evaluate for the kinematics of `bodies`.
    pub fn kinematic_support(&self, bodies: &[BodyId]) -> Vec<bool> {
        let mut needed = vec![false; self.bodies.len()];
        for &b in bodies {
            let mut k = b;
            while !needed[k.0] {
                needed[k.0] = true;
                if k == BodyId::GROUND {
                    break;
                }
                k = self.bodies[k.0].parent;
            }
        }
        needed
    }
    /// Coordinates whose motion moves body `b` (the joints on its path to the ground), sorted.
    pub fn supporting_dofs(&self, b: BodyId) -> Vec<usize> {
        let mut out = Vec::new();
        let mut k = b;
        while k != BodyId::GROUND {
            let body = &self.bodies[k.0];
            out.extend(body.v_offset..body.v_offset + body.nv);
            k = body.parent;
        }
        out.sort_unstable();
        out
    }
}
