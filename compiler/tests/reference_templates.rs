//! The generated crates' reference tests are templates of the compiler
//! (`compiler/templates/reference/`); here they are compiled, linted and run as they are,
//! against the committed Puma crate and its generated data — so a template that does not
//! build, or warns, fails here and not first in a freshly generated crate.
#![allow(clippy::needless_range_loop)]

use puma560::*;

// The frames' data is read by the tests written per frame (the crate's), not a template.
#[path = "../../generated/puma560/tests/reference/data.rs"]
#[allow(dead_code)]
mod data;

use data::*;

include!("../templates/reference/core.rs");
include!("../templates/reference/forward.rs");
include!("../templates/reference/identification.rs");
include!("../templates/reference/culled.rs");
include!("../templates/reference/split.rs");

/// The helpers of the `nalgebra` wrappers' tests, each used as the generated tests use it.
mod nalgebra_wrappers {
    use super::*;

    include!("../templates/reference/nalgebra.rs");

    #[test]
    fn the_helpers_compare_entry_by_entry() {
        let (q, qd) = (vector(&Q[0]), vector(&QD[0]));
        same_vector("gravity", 0, &na::gravity(&q), &gravity(&Q[0]));
        same_matrix(
            "coriolis_matrix",
            0,
            &na::coriolis_matrix(&q, &qd),
            &coriolis_matrix(&Q[0], &QD[0]),
        );
        let m = matrix(&INERTIA[0]);
        assert_eq!(m[(0, 1)], INERTIA[0][0][1]);
    }
}
