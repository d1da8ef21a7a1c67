//! The committed header is what cbindgen makes of the crate today (regenerate with
//! `TURB_BLESS=1 cargo test -p turb-capi --test header`).

#[test]
fn the_committed_header_is_cbindgens() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let config = cbindgen::Config::from_file(format!("{dir}/cbindgen.toml")).unwrap();
    let mut made = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut made);
    let path = format!("{dir}/include/turb_capi.h");
    if std::env::var_os("TURB_BLESS").is_some() {
        std::fs::write(&path, &made).unwrap();
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        made == committed,
        "{path} is not current: run TURB_BLESS=1 cargo test -p turb-capi --test header"
    );
}
