//! [`impl_dynamics!`](crate::impl_dynamics): the model traits for a crate `symdyn build`
//! wrote, which has no dependency on this one (its functions return tuples where the
//! traits return named structs).

/// Implements [`Dynamics`](crate::Dynamics), [`Kinematics`](crate::Kinematics),
/// [`Frames`](crate::Frames) (the crate's `FRAMES`, `frame_pose`, `frame_jacobian` and
/// `frame_jdot_qd`), [`Derivatives`](crate::Derivatives) and [`Parameterised`](crate::Parameterised) for `$ty`
/// (a zero-sized type, whose methods ignore `self`) by calling the free functions of a
/// crate written by `symdyn build` (named `$krate`), so the generated crate needs no
/// dependency on this one. Every function is the generated crate's own.
///
/// The traits are `Dynamics<DOF, NQ>` and the rest, so a floating-base crate (`symdyn build
/// --floating`, whose `q` is one longer than its velocities) takes the same call:
/// `impl_dynamics!(Hyq, hyq)`. A kinematics-only crate (a model whose `M` has no inverse:
/// no `forward_dynamics`, `inverse_inertia` or `forward_derivatives`) takes
/// `impl_dynamics!(Irb140, irb140, kinematics_only)`: no `Derivatives`, and `Dynamics`'
/// own forward dynamics and `M⁻¹` (NaN for its singular `M`).
///
/// ```ignore
/// struct Puma;
/// symdyn_runtime::impl_dynamics!(Puma, puma560);
/// let g = Puma.gravity(&[0.0; 6]);
/// let identified = symdyn_runtime::WithParameters::new(Puma, puma560::BASE_VALUES);
/// ```
#[macro_export]
macro_rules! impl_dynamics {
    ($ty:ty, $krate:ident) => {
        $crate::impl_dynamics!(@model $ty, $krate, {
            fn forward_dynamics(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                tau: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::forward_dynamics(q, qd, tau)
            }
            fn inverse_inertia(&self, q: &[f64; $krate::NQ]) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::inverse_inertia(q)
            }
        });
        $crate::impl_dynamics!(@derivatives $ty, $krate);
        $crate::impl_dynamics!(@parameterised $ty, $krate);
    };
    ($ty:ty, $krate:ident, kinematics_only) => {
        $crate::impl_dynamics!(@model $ty, $krate, {});
        $crate::impl_dynamics!(@parameterised $ty, $krate);
    };
    (@model $ty:ty, $krate:ident, { $($forward:tt)* }) => {
        impl $crate::Dynamics<{ $krate::DOF }, { $krate::NQ }> for $ty {
            fn torque(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::torque(q, qd, qdd)
            }
            fn inertia(&self, q: &[f64; $krate::NQ]) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::inertia(q)
            }
            fn gravity(&self, q: &[f64; $krate::NQ]) -> [f64; $krate::DOF] {
                $krate::gravity(q)
            }
            fn coriolis(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::coriolis(q, qd)
            }
            fn bias(&self, q: &[f64; $krate::NQ], qd: &[f64; $krate::DOF]) -> [f64; $krate::DOF] {
                $krate::bias(q, qd)
            }
            $($forward)*
        }
        impl $crate::Kinematics<{ $krate::DOF }, { $krate::NQ }> for $ty {
            fn jacobian0(&self, q: &[f64; $krate::NQ]) -> [[f64; $krate::DOF]; 6] {
                $krate::jacobian0(q)
            }
            fn fkine(&self, q: &[f64; $krate::NQ]) -> [[f64; 4]; 4] {
                $krate::fkine(q)
            }
        }
        impl $crate::Frames<{ $krate::DOF }, { $krate::NQ }> for $ty {
            fn frame_count(&self) -> usize {
                $krate::FRAMES.len()
            }
            fn frame_name(&self, frame: usize) -> Option<&str> {
                $krate::FRAMES.get(frame).copied()
            }
            fn frame_pose(&self, frame: usize, q: &[f64; $krate::NQ]) -> [[f64; 4]; 4] {
                $krate::frame_pose(frame, q)
            }
            fn frame_jacobian(
                &self,
                frame: usize,
                q: &[f64; $krate::NQ],
                reference: $crate::ReferenceFrame,
            ) -> [[f64; $krate::DOF]; 6] {
                $krate::frame_jacobian(frame, q, $crate::impl_dynamics!(@reference $krate, reference))
            }
            fn frame_jdot_qd(
                &self,
                frame: usize,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                reference: $crate::ReferenceFrame,
            ) -> [f64; 6] {
                $krate::frame_jdot_qd(frame, q, qd, $crate::impl_dynamics!(@reference $krate, reference))
            }
        }
    };
    (@derivatives $ty:ty, $krate:ident) => {
        impl $crate::Derivatives<{ $krate::DOF }, { $krate::NQ }> for $ty {
            fn torque_derivatives(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> $crate::TorqueDerivatives<{ $krate::DOF }> {
                let (dq, dqd) = $krate::torque_derivatives(q, qd, qdd);
                $crate::TorqueDerivatives { dq, dqd }
            }
            fn coriolis_matrix(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
            ) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::coriolis_matrix(q, qd)
            }
            fn forward_derivatives(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                tau: &[f64; $krate::DOF],
            ) -> $crate::ForwardDerivatives<{ $krate::DOF }> {
                let (dq, dqd, inverse_inertia) = $krate::forward_derivatives(q, qd, tau);
                $crate::ForwardDerivatives { dq, dqd, inverse_inertia }
            }
        }
    };
    (@reference $krate:ident, $reference:ident) => {
        match $reference {
            $crate::ReferenceFrame::Local => $krate::ReferenceFrame::Local,
            $crate::ReferenceFrame::World => $krate::ReferenceFrame::World,
            $crate::ReferenceFrame::LocalWorldAligned => $krate::ReferenceFrame::LocalWorldAligned,
        }
    };
    (@parameterised $ty:ty, $krate:ident) => {
        impl $crate::Parameterised<{ $krate::DOF }, { $krate::BASE_COUNT }, { $krate::NQ }> for $ty {
            const BASE_VALUES: [f64; $krate::BASE_COUNT] = $krate::BASE_VALUES;
            const BASE_IS_FRICTION: [bool; $krate::BASE_COUNT] = $krate::BASE_IS_FRICTION;
            fn torque_with(
                &self,
                p: &[f64; $krate::BASE_COUNT],
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::torque_with(p, q, qd, qdd)
            }
            fn torque_with_derivatives(
                &self,
                p: &[f64; $krate::BASE_COUNT],
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> $crate::TorqueDerivatives<{ $krate::DOF }> {
                let (dq, dqd) = $krate::torque_with_derivatives(p, q, qd, qdd);
                $crate::TorqueDerivatives { dq, dqd }
            }
            fn regressor(
                &self,
                q: &[f64; $krate::NQ],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [[f64; $krate::BASE_COUNT]; $krate::DOF] {
                $krate::regressor(q, qd, qdd)
            }
        }
    };
}
