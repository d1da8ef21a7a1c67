//! The thesis's crude gust matrices (variants a and b): the columns of A by state name.

use turb_ade::crude_bt;
use turb_vehicles::presets::{nasa_quad, uh60};

#[test]
fn the_variants_keep_or_zero_the_kinematic_rows() {
    for v in [uh60().unwrap(), nasa_quad().unwrap()] {
        let a_cols = crude_bt(&v, true);
        let no_kin = crude_bt(&v, false);
        assert_eq!(a_cols[(7, 4)], 1.0, "theta' = q");
        assert_eq!(no_kin[(7, 4)], 0.0);
        assert_eq!(a_cols[(2, 2)], v.a()[(2, 2)]);
    }
}

#[test]
fn crude_gust_matrix_takes_the_columns_by_state_name() {
    // the 4-state Iris model (u q theta delta_lag) has no v, w, p, r: those columns are zero
    // (this used to index past the end of A)
    let v = turb_vehicles::presets::preset("iris-plus-longitudinal").unwrap().unwrap();
    for kin in [true, false] {
        let bt = crude_bt(&v, kin);
        assert_eq!((bt.nrows(), bt.ncols()), (4, 6));
        for i in 0..4 {
            let kinematic = v.state_names()[i] == "theta";
            let keep = kin || !kinematic;
            assert_eq!(bt[(i, 0)], if keep { v.a()[(i, 0)] } else { 0.0 });
            assert_eq!(bt[(i, 4)], if keep { v.a()[(i, 1)] } else { 0.0 });
            for j in [1, 2, 3, 5] {
                assert_eq!(bt[(i, j)], 0.0);
            }
        }
    }
}
