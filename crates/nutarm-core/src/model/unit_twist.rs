//! A joint's unit twist S in its child's frame, sorted by its zeros. Nearly every joint
//! turns or slides along ±x, ±y or ±z of its frame (PoE, DH and most URDF joints): then
//! S = ±(e_k, 0) or ±(0, e_k), and the products with it in the dynamics (S q̇, v ×ₘ S q̇,
//! Sᵀ f) are one entry or one permutation instead of full 6-vector arithmetic.

use crate::lie::{cross, Twist, Vec3, Wrench};

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum UnitTwist {
    /// S = sign (e_k, 0): a revolute joint about a coordinate axis.
    Spin { k: u8, sign: f64 },
    /// S = sign (0, e_k): a prismatic joint along a coordinate axis.
    Slide { k: u8, sign: f64 },
    /// Any other S (helical joints, skew axes).
    General(Twist),
}

impl UnitTwist {
    /// Sorts `s`; exact zeros and unit entries only, so the sorted form is the same S.
    pub(crate) fn of(s: Twist) -> UnitTwist {
        let coordinate = |a: Vec3| -> Option<(u8, f64)> {
            match a {
                [x, 0.0, 0.0] if x.abs() == 1.0 => Some((0, x)),
                [0.0, y, 0.0] if y.abs() == 1.0 => Some((1, y)),
                [0.0, 0.0, z] if z.abs() == 1.0 => Some((2, z)),
                _ => None,
            }
        };
        match (coordinate(s.w), coordinate(s.v)) {
            (Some((k, sign)), None) if s.v == [0.0; 3] => UnitTwist::Spin { k, sign },
            (None, Some((k, sign))) if s.w == [0.0; 3] => UnitTwist::Slide { k, sign },
            _ => UnitTwist::General(s),
        }
    }

    /// The link's velocity and acceleration from its parent's `v` and `a` (already in
    /// the link's frame) across the joint moving at `qd`, `qdd`: v' = v + S q̇ and
    /// a' = a + S q̈ + v' ×ₘ S q̇ (the velocity-product term). One match for both, as
    /// a match per product branched on the joint's kind again each time.
    #[inline(always)]
    pub(crate) fn motion(&self, v: &Twist, a: &Twist, qd: f64, qdd: f64) -> (Twist, Twist) {
        match *self {
            UnitTwist::Spin { k, sign } => {
                let c = sign * qd;
                let w = add_entry(v.w, k, c);
                let a = Twist {
                    w: add(add_entry(a.w, k, sign * qdd), cross_axis(c, w, k)),
                    v: add(a.v, cross_axis(c, v.v, k)),
                };
                (Twist { w, v: v.v }, a)
            }
            UnitTwist::Slide { k, sign } => {
                let c = sign * qd;
                let a = Twist {
                    w: a.w,
                    v: add(add_entry(a.v, k, sign * qdd), cross_axis(c, v.w, k)),
                };
                (
                    Twist {
                        w: v.w,
                        v: add_entry(v.v, k, c),
                    },
                    a,
                )
            }
            UnitTwist::General(s) => {
                let scaled = |t: &Twist, c: f64| Twist {
                    w: std::array::from_fn(|r| t.w[r] + c * s.w[r]),
                    v: std::array::from_fn(|r| t.v[r] + c * s.v[r]),
                };
                let v = scaled(v, qd);
                let (sw, sv) = (s.w.map(|x| qd * x), s.v.map(|x| qd * x));
                let a = scaled(a, qdd);
                let a = Twist {
                    w: add(a.w, cross(v.w, sw)),
                    v: add(a.v, add(cross(v.w, sv), cross(v.v, sw))),
                };
                (v, a)
            }
        }
    }

    /// Sᵀ f: the effort along the joint of the wrench f carried across it.
    #[inline(always)]
    pub(crate) fn power(&self, f: &Wrench) -> f64 {
        match *self {
            UnitTwist::Spin { k, sign } => sign * entry(f.m, k),
            UnitTwist::Slide { k, sign } => sign * entry(f.f, k),
            UnitTwist::General(s) => s.power(*f),
        }
    }
}

// The helpers below take k apart in one arm per axis, so that every index is fixed:
// indexing by k at run time sent the vector through memory, and the reload that
// followed the store stalled (as in `model::step::turn`).

#[inline(always)]
fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// x + c e_k.
#[inline(always)]
fn add_entry(x: Vec3, k: u8, c: f64) -> Vec3 {
    match k {
        0 => [x[0] + c, x[1], x[2]],
        1 => [x[0], x[1] + c, x[2]],
        _ => [x[0], x[1], x[2] + c],
    }
}

/// x_k.
#[inline(always)]
fn entry(x: Vec3, k: u8) -> f64 {
    match k {
        0 => x[0],
        1 => x[1],
        _ => x[2],
    }
}

/// x × (c e_k), with the zero products left out.
#[inline(always)]
fn cross_axis(c: f64, x: Vec3, k: u8) -> Vec3 {
    match k {
        0 => [0.0, c * x[2], -c * x[1]],
        1 => [-c * x[2], 0.0, c * x[0]],
        _ => [c * x[1], -c * x[0], 0.0],
    }
}

#[cfg(test)]
mod tests {
    //! Each sorted form against the full 6-vector arithmetic on the same S, for every
    //! coordinate axis, both signs and a skew axis, over seeded twists and wrenches.
    use super::UnitTwist;
    use crate::algo::rng::SplitMix64;
    use crate::lie::{cross, Twist, Wrench};

    #[test]
    fn sorted_products_equal_the_full_ones() {
        let mut rng = SplitMix64::new(11);
        let mut draw = || -> [f64; 3] { std::array::from_fn(|_| rng.uniform(-2.0, 2.0)) };
        let mut cases = Vec::new();
        for k in 0..3 {
            for sign in [1.0, -1.0] {
                let mut e = [0.0; 3];
                e[k] = sign;
                cases.push((Twist { w: e, v: [0.0; 3] }, "spin"));
                cases.push((Twist { w: [0.0; 3], v: e }, "slide"));
            }
        }
        cases.push((
            Twist {
                w: [0.6, 0.0, 0.8],
                v: [0.0, 0.05, 0.0],
            },
            "general",
        ));
        for (s, kind) in cases {
            let sorted = UnitTwist::of(s);
            let is = match sorted {
                UnitTwist::Spin { .. } => "spin",
                UnitTwist::Slide { .. } => "slide",
                UnitTwist::General(_) => "general",
            };
            assert_eq!(is, kind, "S = {s:?}");
            for _ in 0..50 {
                let (v, a) = (
                    Twist {
                        w: draw(),
                        v: draw(),
                    },
                    Twist {
                        w: draw(),
                        v: draw(),
                    },
                );
                let f = Wrench {
                    m: draw(),
                    f: draw(),
                };
                let (qd, qdd) = (draw()[0], draw()[0]);
                let scaled = |c: f64| (s.w.map(|x| c * x), s.v.map(|x| c * x));
                let ((dw, dv), (ddw, ddv)) = (scaled(qd), scaled(qdd));
                let vw: [f64; 3] = std::array::from_fn(|r| v.w[r] + dw[r]);
                let vv: [f64; 3] = std::array::from_fn(|r| v.v[r] + dv[r]);
                let (cw, cv1, cv2) = (cross(vw, dw), cross(vw, dv), cross(vv, dw));
                let aw: [f64; 3] = std::array::from_fn(|r| a.w[r] + ddw[r] + cw[r]);
                let av: [f64; 3] = std::array::from_fn(|r| a.v[r] + ddv[r] + cv1[r] + cv2[r]);
                let (v1, a1) = sorted.motion(&v, &a, qd, qdd);
                for r in 0..3 {
                    assert!((v1.w[r] - vw[r]).abs() <= 1e-15);
                    assert!((v1.v[r] - vv[r]).abs() <= 1e-15);
                    assert!((a1.w[r] - aw[r]).abs() <= 1e-13);
                    assert!((a1.v[r] - av[r]).abs() <= 1e-13);
                }
                assert!((sorted.power(&f) - s.power(f)).abs() <= 1e-14);
            }
        }
    }
}
