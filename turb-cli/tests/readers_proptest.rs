//! The readers of user files never panic: arbitrary bytes, and valid files with arbitrary
//! bytes spliced in, give a value or an error (property tests).

use proptest::prelude::*;
use turb::output::Table;
use turb::output::limits::Limits;

const SCENARIO: &str = include_str!("../../scenarios/thesis/nasa_quad.toml");
const CSV: &str = "time,u,w\n0,1,2\n0.01,-1.5,3e-3\n0.02,2,4\n";
const MODEL: &str =
    r#"{"a": [[-1, 0], [1, -2]], "b": [[1], [0]], "c": [[0, 1]], "d": [[0]], "dt": null}"#;

/// `base` with `insert` spliced in at `at` (a byte offset, wrapped), replacing `cut` bytes.
fn splice(base: &[u8], at: usize, cut: usize, insert: &[u8]) -> Vec<u8> {
    let at = at % (base.len() + 1);
    let end = (at + cut).min(base.len());
    [&base[..at], insert, &base[end..]].concat()
}

fn read_csv_bytes(bytes: &[u8]) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.csv");
    std::fs::write(&p, bytes).unwrap();
    if let Ok(t) = Table::read_csv(&p.to_string_lossy(), &Limits::default()) {
        // what is read is a table: named, equal-length, finite columns
        assert!(t.rows() > 0 && t.columns.iter().all(|c| c.len() == t.rows()));
        assert!(t.columns.iter().flatten().all(|v| v.is_finite()));
    }
}

fn read_model_bytes(bytes: &[u8], ext: &str) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join(format!("m.{ext}"));
    std::fs::write(&p, bytes).unwrap();
    let limits = turb::output::limits::Limits::default();
    if let Ok(m) = turb_cli::model_io::read_model(&p.to_string_lossy(), &limits) {
        assert!(m.to_state_space().is_ok());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn csv_reader_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        read_csv_bytes(&bytes);
    }

    #[test]
    fn csv_reader_never_panics_on_damaged_files(
        at in any::<usize>(), cut in 0usize..8, insert in "[0-9a-z,.\\-+eEn\n\r \"]{0,12}"
    ) {
        read_csv_bytes(&splice(CSV.as_bytes(), at, cut, insert.as_bytes()));
    }

    #[test]
    fn model_reader_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        read_model_bytes(&bytes, "json");
        read_model_bytes(&bytes, "toml");
    }

    #[test]
    fn model_reader_never_panics_on_damaged_files(
        at in any::<usize>(), cut in 0usize..8, insert in "[0-9\\[\\]{},.:\\-e\" a-z]{0,12}"
    ) {
        read_model_bytes(&splice(MODEL.as_bytes(), at, cut, insert.as_bytes()), "json");
    }

    #[test]
    fn scenario_parser_never_panics(text in "\\PC{0,300}") {
        let _ = turb::study::parse(&text, "x.toml");
    }

    #[test]
    fn scenario_parser_never_panics_on_damaged_scenarios(
        at in any::<usize>(), cut in 0usize..12,
        insert in "[0-9a-z_=\\[\\]\".,\\-+\n ]{0,16}|1e308|nan|inf|-1|0|18446744073709551615"
    ) {
        let damaged = splice(SCENARIO.as_bytes(), at, cut, insert.as_bytes());
        if let Ok(text) = String::from_utf8(damaged) {
            let _ = turb::study::parse(&text, "x.toml");
        }
    }
}
