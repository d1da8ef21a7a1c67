//! `cargo xtask fmu [--out FILE] [--profile dev|release]`: `turb-wind.fmu`, the FMI 2.0
//! co-simulation FMU of the wind environment: `modelDescription.xml` from
//! `turb_fmu::model::model_description` and the `turb-fmu` library built in the profile as
//! `binaries/linux64/turb_wind.so`, in a zip archive (entries stored), written atomically to
//! a file ending in `.fmu` (checked before anything is built).

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use turb_fmu::model::{MODEL_IDENTIFIER, model_description};

/// Builds the library in `profile` and writes the FMU to `out`.
pub fn fmu(out: &Path, profile: &str) -> Result<PathBuf, String> {
    if !(cfg!(target_os = "linux") && cfg!(target_arch = "x86_64")) {
        return Err("the FMU is built for linux64 only (binaries/linux64)".into());
    }
    // the target first (an `.fmu` in an existing folder): nothing is built for a bad one
    let fmu_file = turb_output::FileTarget::check(out, &["fmu"]).map_err(|e| e.to_string())?;
    let folder = match profile {
        "dev" => "debug",
        "release" => "release",
        p => return Err(format!("--profile must be dev or release, got '{p}'")),
    };
    if !crate::cargo(&["build", "--quiet", "-p", "turb-fmu", "--profile", profile]) {
        return Err("cargo build -p turb-fmu failed".into());
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::root().join("target"));
    let library = target.join(folder).join("libturb_fmu.so");
    let binary = std::fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let stored = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .unix_permissions(0o755);
    let entries = [
        ("modelDescription.xml".to_string(), model_description().into_bytes()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), binary),
    ];
    for (name, bytes) in &entries {
        zip.start_file(name.as_str(), stored).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    let bytes = zip.finish().map_err(|e| e.to_string())?.into_inner();
    turb_output::write_atomic(&fmu_file, &bytes).map_err(|e| e.to_string())?;
    Ok(out.to_path_buf())
}
