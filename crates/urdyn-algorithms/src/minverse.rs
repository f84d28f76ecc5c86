//! The inverse of the joint-space mass matrix, `M⁻¹(q)`, without forming or factoring `M`:
//! Carpentier's O(n²) three-pass algorithm on the articulated-body recursion (Pinocchio's
//! `computeMinverse`), in a frame with world axes and the origin at body 1.
//!
//! Pass 1 places the bodies and writes each joint's `Sᵢ` and `Iᴬᵢ = Iᵢ`. Pass 2 (leaves to
//! root): `Uᵢ = IᴬᵢSᵢ`, `Dᵢ = SᵢᵀUᵢ`, `M⁻¹ᵢᵢ = Dᵢ⁻¹`, `M⁻¹ᵢ,sub = −Dᵢ⁻¹Sᵢᵀ F_sub` over the
//! columns of i's descendants, `F_subtree(i) += Uᵢ M⁻¹ᵢ,subtree(i)`, `Iᴬ_λ += Iᴬᵢ − UᵢDᵢ⁻¹Uᵢᵀ`.
//! Pass 3 (root to leaves): `M⁻¹ᵢ,≥ᵢ −= Dᵢ⁻¹Uᵢᵀ F_λ,≥ᵢ`, `Fᵢ,≥ᵢ = Sᵢ M⁻¹ᵢ,≥ᵢ + F_λ,≥ᵢ`. The
//! upper triangle is mirrored into the full symmetric matrix. Each `Dᵢ` is factored with the
//! pivot rule of `PIVOT_TOLERANCE`.
//!
//! Models with mimic joints (a constraint the recursion cannot absorb) get `M⁻¹` from the
//! Cholesky factor of the CRBA mass matrix instead.

use crate::Data;
use crate::crba::{crba, require_derivatives};
use crate::kinematics::{move_forces, moved_matrix, place_body_with_offset, shifted_motion};
use nalgebra::{DMatrix, Matrix6};
use urdyn_model::internals::{cholesky_tested, pivot_scale, regular, spd_inverse_from_factor};
use urdyn_model::{DynamicsError, InputError, JointModel, Model};
use urdyn_spatial::{Real, Transform, dot6};

/// `M⁻¹(q)` (nv × nv, full and symmetric), written to and returned as `data.minv()`.
/// Fails with [`DynamicsError::Singular`] when a joint sees no inertia.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let minv = urdyn_algorithms::mass_matrix_inverse(&model, &mut data, &[0.3]).unwrap();
/// assert!((minv[(0, 0)] - 0.5).abs() < 1e-15); // 1 / (m L²)
/// ```
pub fn mass_matrix_inverse<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DMatrix<S>, DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_derivatives(data)?;
    require_minv(data)?;
    minv_core(model, data, q)?;
    Ok(&data.minv)
}

/// [`mass_matrix_inverse`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn mass_matrix_inverse_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DMatrix<S>, DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_derivatives(data)?;
    require_minv(data)?;
    minv_core_inline(model, data, q)?;
    Ok(&data.minv)
}

/// Fails unless `data` has the workspace of M⁻¹ and the derivatives (see
/// [`DERIVATIVES_NV_LIMIT`](crate::DERIVATIVES_NV_LIMIT)).
pub(crate) fn require_minv<S: Real>(data: &Data<S>) -> Result<(), InputError> {
    if data.minv_ws.available {
        Ok(())
    } else {
        Err(InputError::Data(format!(
            "this Data has no workspace for M⁻¹ and the derivatives: Data::new allocates it for nv ≤ {} (this model has nv = {})",
            crate::DERIVATIVES_NV_LIMIT,
            data.tau.len()
        )))
    }
}

crate::inlining::with_inlined_twin! {
    /// `M⁻¹` into `data.minv` (inputs checked).
    pub(crate) fn minv_core / minv_core_inline<S: Real>(
        model: &Model<S>,
        data: &mut Data<S>,
        q: &[S],
    ) -> Result<(), DynamicsError> {
        if !model.mimic().is_identity() {
            return minv_by_cholesky(model, data, q);
        }
        let nv = model.nv();
        let nb = model.nbodies();
        // Pass 1.
        // World axes about each body's own origin (see `place_body_with_offset`): quantities move
        // between bodies by the offsets only, so M⁻¹ is exact however far the robot is.
        data.world_x_body[0] = Transform::identity();
        for i in 1..nb {
            let (axes_only, d) = place_body_with_offset(model, data, i, q);
            let joint = &model.joints()[i];
            let c0 = joint.idx_v_tree();
            joint.kind().columns_rotated(
                &axes_only.rotation,
                &mut data.minv_ws.j.as_mut_slice()[6 * c0..6 * (c0 + joint.nv())],
            );
            data.minv_ws.ia[i] = model.inertias()[i].rotated(&axes_only.rotation).matrix();
            data.minv_ws.offsets[i] = d;
        }
        // Pass 2.
        let Data {
            minv, minv_ws: ws, ..
        } = data;
        let m = minv.as_mut_slice(); // column-major: (r, c) at c·nv + r
        m.fill(S::zero());
        let (f_pass2, f_bodies) = ws.f.split_at_mut(1);
        let f0 = f_pass2[0].as_mut_slice();
        f0.fill(S::zero());
        let joints = model.joints();
        for i in (1..nb).rev() {
            let joint = &joints[i];
            let (c0, n) = (joint.idx_v_tree(), joint.nv());
            let end = c0 + model.nv_subtree()[i];
            let p = model.parents()[i];
            let js = ws.j.as_slice();
            let ia = &ws.ia[i];
            if n == 1 {
                // The 1-DoF step (almost every joint): scalars instead of the n × n algebra.
                let s6 = &js[6 * c0..6 * c0 + 6];
                let s = nalgebra::Vector6::from_column_slice(s6);
                let u = ia * s;
                let d = dot6(s6, u.as_slice());
                if !regular(d, pivot_scale(ia, &s)) {
                    return Err(DynamicsError::Singular {
                        joint: joint.name().to_string(),
                        pivot: d.re(),
                    });
                }
                let dinv = S::one() / d;
                m[c0 * nv + c0] = dinv;
                let sd = s * dinv;
                for c in c0 + 1..end {
                    m[c * nv + c0] = -dot6(sd.as_slice(), &f0[6 * c..6 * c + 6]);
                }
                if p != 0 || end == c0 + 1 {
                    let leaf = end == c0 + 1;
                    for c in c0..end {
                        let fc = &mut f0[6 * c..6 * c + 6];
                        let x = m[c * nv + c0];
                        for r in 0..6 {
                            fc[r] = if leaf { S::zero() } else { fc[r] } + u[r] * x;
                        }
                    }
                }
                let ud = u * dinv;
                ws.udinv[i].set_column(0, &ud); // the only column pass 3 reads for n = 1
                if p != 0 {
                    let off = ws.offsets[i];
                    move_forces(&mut f0[6 * c0..6 * end], &off);
                    // Iᴬ_λ += T(d)(Iᴬᵢ − u uᵀ / d).
                    let (head, tail) = ws.ia.split_at_mut(i);
                    let (child, parent) = (&tail[0], &mut head[p]);
                    *parent += moved_matrix(&(child - ud * u.transpose()), &off);
                }
                continue;
            }
            // U = Iᴬ S and D = Sᵀ U, column by column (n ≤ 6).
            let mut u = [[S::zero(); 6]; 6];
            let mut d = Matrix6::zeros();
            let mut scale = [S::zero(); 6];
            for k in 0..n {
                let s = nalgebra::Vector6::from_column_slice(&js[6 * (c0 + k)..6 * (c0 + k) + 6]);
                let col = ia * s;
                u[k].copy_from_slice(col.as_slice());
                scale[k] = pivot_scale(ia, &s);
                for kk in 0..n {
                    d[(kk, k)] = dot6(&js[6 * (c0 + kk)..6 * (c0 + kk) + 6], col.as_slice());
                }
            }
            let l = cholesky_tested(&d, n, &scale).map_err(|(_, pivot)| DynamicsError::Singular {
                joint: joint.name().to_string(),
                pivot,
            })?;
            let dinv = spd_inverse_from_factor(&l, n);
            for a in 0..n {
                for b in 0..n {
                    m[(c0 + b) * nv + c0 + a] = dinv[(a, b)];
                }
            }
            if end > c0 + n {
                // M⁻¹ᵢ,children = −(Sᵢ Dᵢ⁻¹)ᵀ F_children.
                for a in 0..n {
                    let mut sd = [S::zero(); 6];
                    for b in 0..n {
                        let sb = &js[6 * (c0 + b)..6 * (c0 + b) + 6];
                        for r in 0..6 {
                            let t = sb[r] * dinv[(b, a)];
                            sd[r] += t;
                        }
                    }
                    for c in c0 + n..end {
                        m[c * nv + c0 + a] = -dot6(&sd, &f0[6 * c..6 * c + 6]);
                    }
                }
            }
            if p != 0 || end == c0 + n {
                // F_subtree (+)= U M⁻¹ᵢ,subtree (assigned for a leaf, whose F columns are new).
                let leaf = end == c0 + n;
                for c in c0..end {
                    let fc = &mut f0[6 * c..6 * c + 6];
                    if leaf {
                        fc.fill(S::zero());
                    }
                    for a in 0..n {
                        let x = m[c * nv + c0 + a];
                        for r in 0..6 {
                            let t = u[a][r] * x;
                            fc[r] += t;
                        }
                    }
                }
            }
            // U D⁻¹ for pass 3 and the articulated inertia passed on: Iᴬ − U D⁻¹ Uᵀ.
            let mut udinv = Matrix6::zeros();
            for a in 0..n {
                for b in 0..n {
                    for r in 0..6 {
                        let t = u[b][r] * dinv[(b, a)];
                        udinv[(r, a)] += t;
                    }
                }
            }
            ws.udinv[i] = udinv;
            if p != 0 {
                // Iᴬ_λ += Iᴬᵢ − U D⁻¹ Uᵀ, in place (p < i).
                let (head, tail) = ws.ia.split_at_mut(i);
                let (child, parent) = (tail[0].as_mut_slice(), head[p].as_mut_slice());
                for a in 0..n {
                    for cc in 0..6 {
                        let ua = u[a][cc];
                        for r in 0..6 {
                            let t = udinv[(r, a)] * ua;
                            child[cc * 6 + r] -= t;
                        }
                    }
                }
                let off = ws.offsets[i];
                let moved = moved_matrix(&Matrix6::from_column_slice(child), &off);
                for (x, y) in parent.iter_mut().zip(moved.iter()) {
                    *x += *y;
                }
                move_forces(&mut f0[6 * c0..6 * end], &off);
            }
        }
        // Pass 3 (F of body i at f_bodies[i − 1]).
        for i in 1..nb {
            let joint = &joints[i];
            let (c0, n) = (joint.idx_v_tree(), joint.nv());
            let p = model.parents()[i];
            let js = ws.j.as_slice();
            let (head, tail) = f_bodies.split_at_mut(i - 1);
            let fi = tail[0].as_mut_slice();
            let fp = if p != 0 {
                Some(head[p - 1].as_slice())
            } else {
                None
            };
            let udinv = &ws.udinv[i];
            let off = ws.offsets[i];
            if n == 1 {
                let ud: [S; 6] = udinv.column(0).into_owned().into();
                let s = &js[6 * c0..6 * c0 + 6];
                for c in c0..nv {
                    let out = &mut fi[6 * c..6 * c + 6];
                    match fp {
                        Some(fp) => {
                            // The parent's column, about this body's origin.
                            let fc = &shifted_motion(&fp[6 * c..6 * c + 6], &off);
                            let x = m[c * nv + c0] - dot6(&ud, fc);
                            m[c * nv + c0] = x;
                            for r in 0..6 {
                                out[r] = fc[r] + s[r] * x;
                            }
                        }
                        None => {
                            let x = m[c * nv + c0];
                            for r in 0..6 {
                                out[r] = s[r] * x;
                            }
                        }
                    }
                }
                continue;
            }
            for c in c0..nv {
                let fc = fp.map(|fp| shifted_motion(&fp[6 * c..6 * c + 6], &off));
                if let Some(fc) = &fc {
                    for a in 0..n {
                        let s: S = (0..6).map(|r| udinv[(r, a)] * fc[r]).sum();
                        m[c * nv + c0 + a] -= s;
                    }
                }
                let out = &mut fi[6 * c..6 * c + 6];
                match &fc {
                    Some(fc) => out.copy_from_slice(fc),
                    None => out.fill(S::zero()),
                }
                for a in 0..n {
                    let x = m[c * nv + c0 + a];
                    let s = &js[6 * (c0 + a)..6 * (c0 + a) + 6];
                    for r in 0..6 {
                        out[r] += s[r] * x;
                    }
                }
            }
        }
        // Mirror the upper triangle.
        for c in 0..nv {
            for r in c + 1..nv {
                m[c * nv + r] = m[r * nv + c];
            }
        }
        Ok(())
    }
}

/// Mimic models: `M⁻¹` from the Cholesky factor of the CRBA `M`.
fn minv_by_cholesky<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<(), DynamicsError> {
    crba(model, data, q);
    let nv = model.nv();
    let Data {
        mass_matrix,
        cholesky,
        minv,
        ..
    } = data;
    for c in 0..nv {
        for r in 0..nv {
            cholesky.factor[(r, c)] = mass_matrix[(r, c)];
        }
    }
    let res = crate::dense::cholesky_in_place(&mut cholesky.factor, &mut cholesky.stack);
    let singular = |k: usize, pivot: f64| DynamicsError::Singular {
        joint: model
            .coordinate_bodies()
            .iter()
            .map(|&b| &model.joints()[b])
            .find(|j| k >= j.idx_v() && k < j.idx_v() + j.nv())
            .map_or_else(|| format!("#{k}"), |j| j.name().to_string()),
        pivot,
    };
    if let Err(index) = res {
        return Err(singular(index, f64::NAN));
    }
    for k in 0..nv {
        let lkk = cholesky.factor[(k, k)];
        if !regular(lkk * lkk, mass_matrix[(k, k)]) {
            return Err(singular(k, (lkk * lkk).re()));
        }
    }
    minv.fill(S::zero());
    minv.fill_diagonal(S::one());
    crate::dense::cholesky_solve_in_place(
        &cholesky.factor,
        minv.as_mut_slice(),
        nv,
        &mut cholesky.stack,
    );
    Ok(())
}
