//! The preset and CETI model lists are spelled once, by their enums (`Preset::NAMES`,
//! `CetiKind::NAMES` through `turb_names::names!`): the help text, the command line's errors
//! and the scenario schema's errors list exactly those names, in that order. (Python's
//! errors are checked against the same lists in `turb-py/tests/test_names.py`.)

mod common;

use common::turb;
use turb::ceti::CetiKind;
use turb::vehicles::Preset;

/// The comma-separated list that follows `opening` in `text`, up to `closing`.
fn list_after<'a>(text: &'a str, opening: &str, closing: char) -> Vec<&'a str> {
    let at = text.find(opening).unwrap_or_else(|| panic!("no '{opening}' in: {text}"));
    let rest = &text[at + opening.len()..];
    let end =
        rest.find(closing).unwrap_or_else(|| panic!("no '{closing}' after '{opening}' in: {text}"));
    rest[..end].split(", ").collect()
}

/// The possible values clap lists for `flag` in `help`.
fn possible_values<'a>(help: &'a str, flag: &str) -> Vec<&'a str> {
    let line = help
        .lines()
        .find(|l| l.trim_start().starts_with(flag))
        .unwrap_or_else(|| panic!("no {flag} in help"));
    list_after(line, "[possible values: ", ']')
}

#[test]
fn help_lists_the_enums_names() {
    let (_, vehicle, _) = turb(&["vehicle", "--help"]);
    assert_eq!(possible_values(&vehicle, "--preset"), Preset::NAMES);
    let (_, ceti, _) = turb(&["ceti", "--help"]);
    assert_eq!(possible_values(&ceti, "--model"), CetiKind::NAMES);
    let (_, ade, _) = turb(&["ade", "--help"]);
    assert_eq!(possible_values(&ade, "--ceti"), CetiKind::NAMES);
}

#[test]
fn command_line_errors_list_the_enums_names() {
    let (code, _, err) = turb(&["vehicle", "--preset", "x"]);
    assert_eq!(code, 2);
    assert_eq!(list_after(&err, "[possible values: ", ']'), Preset::NAMES);
    let (code, _, err) = turb(&["simulate", "--vehicle", "x", "--gusts", "g.csv"]);
    assert_eq!(code, 2);
    assert_eq!(list_after(&err, "not a preset (", ')'), Preset::NAMES);
    let (code, _, err) = turb(&["ade", "--ceti", "x"]);
    assert_eq!(code, 2);
    assert_eq!(list_after(&err, "[possible values: ", ']'), CetiKind::NAMES);
}

const HEADER: &str =
    "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.1\nduration_s = 1.0\nseed = 1\n";

/// The error of a scenario with `body` after a header: from parsing it, or from checking the
/// files and presets it names (`turb::study::inputs`).
fn schema_error(body: &str) -> String {
    let text = format!("{HEADER}{body}");
    turb::study::parse(&text, "s.toml")
        .and_then(|s| turb::study::inputs(&s, std::path::Path::new("s.toml")).map(|_| ()))
        .unwrap_err()
        .to_string()
}

#[test]
fn schema_errors_list_the_enums_names() {
    let e = schema_error("[vehicles.v]\npreset = \"x\"\n");
    assert_eq!(list_after(&e, "unknown preset 'x' (", ')'), Preset::NAMES, "{e}");
    let e = schema_error("[sources.c]\nkind = \"ceti\"\nmodel = \"x\"\n") + "\n";
    assert_eq!(list_after(&e, "CETI model 'x' is not one of ", '\n'), CetiKind::NAMES, "{e}");
    let e = schema_error(
        "[sources.c]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\
         [studies.f]\nkind = \"ceti-ade-fidelity\"\nceti = \"c\"\npreset = \"x\"\nlevels = [\"quasi-static\"]\nbt = [\"columns\"]\nrealizations = 2\n",
    );
    assert_eq!(list_after(&e, "is not a preset (", ')'), Preset::NAMES, "{e}");
}
