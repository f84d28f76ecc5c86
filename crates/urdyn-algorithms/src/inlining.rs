//! A function compiled twice: as written, for the scalar entry points, and force-inlined, for
//! the batch kernels (`crate::batch`).
//!
//! The batch kernels get their instruction set (AVX2, AVX-512) only for code inlined into
//! them; a function they call is compiled for the generic target. Forcing a long pass such as
//! the RNEA derivatives' inline everywhere costs the scalar entry points 10–33 % more
//! instructions (its callers lose registers and no-alias facts), so such a pass is written
//! once inside [`with_inlined_twin!`], which emits it under its name and again, marked
//! `#[inline(always)]`, under the twin's name, which the `_inline` batch entries call.
//!
//! Like every `#[inline(always)]` of the engine (urdyn-spatial, urdyn-model,
//! urdyn-algorithms), the mark applies to optimised builds only
//! (`cfg_attr(not(debug_assertions), …)`): in a test build the forced inlining made
//! urdyn-algorithms take a quarter of an hour to compile, and a test computes the same
//! numbers either way.

/// `with_inlined_twin! { fn name / name_inline<S: Real>(args) -> Ret { body } }` defines
/// `name` as written and `name_inline`, the same body with `#[inline(always)]` (in optimised
/// builds).
macro_rules! with_inlined_twin {
    (
        $(#[$attr:meta])*
        $vis:vis fn $name:ident / $twin:ident <$s:ident: Real>($($arg:ident: $ty:ty),* $(,)?)
        $(-> $ret:ty)?
        $body:block
    ) => {
        $(#[$attr])*
        $vis fn $name<$s: Real>($($arg: $ty),*) $(-> $ret)? $body

        #[doc = concat!("`", stringify!($name), "`, force-inlined for the batch kernels.")]
        #[cfg_attr(not(debug_assertions), inline(always))]
        $vis fn $twin<$s: Real>($($arg: $ty),*) $(-> $ret)? $body
    };
}
pub(crate) use with_inlined_twin;
