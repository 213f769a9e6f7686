//! Writing a report atomically: everything is built in a temporary
//! directory beside the target and renamed into place, so a failure never
//! leaves half a report; an existing target is replaced only when asked.

use std::path::{Path, PathBuf};

/// The files of a report, relative to its directory.
#[derive(Default)]
pub struct Files(pub Vec<(PathBuf, Vec<u8>)>);

#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error("{0} exists; use --force to replace it")]
    Exists(String),
    #[error("{0}: {1}")]
    Io(String, String),
}

fn io(p: &Path, e: std::io::Error) -> WriteError {
    WriteError::Io(p.display().to_string(), e.to_string())
}

pub fn write_atomic(dir: &Path, files: &Files, force: bool) -> Result<(), WriteError> {
    if dir.exists() && !force {
        return Err(WriteError::Exists(dir.display().to_string()));
    }
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| io(&parent, e))?;
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "report".into());
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let result = (|| {
        std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
        // Test hook: `ATB_AUDIT_FAIL_WRITE_AFTER=N` makes the (N+1)-th file
        // write fail as a full disk would, so the tests can prove that a
        // failed write leaves no partial report.
        let fail_after: Option<usize> = std::env::var("ATB_AUDIT_FAIL_WRITE_AFTER")
            .ok()
            .and_then(|v| v.parse().ok());
        for (k, (rel, bytes)) in files.0.iter().enumerate() {
            let p = tmp.join(rel);
            if fail_after.is_some_and(|n| k >= n) {
                return Err(WriteError::Io(
                    p.display().to_string(),
                    "No space left on device (os error 28, injected)".into(),
                ));
            }
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d).map_err(|e| io(d, e))?;
            }
            std::fs::write(&p, bytes).map_err(|e| io(&p, e))?;
        }
        if dir.exists() {
            std::fs::remove_dir_all(dir).map_err(|e| io(dir, e))?;
        }
        std::fs::rename(&tmp, dir).map_err(|e| io(dir, e))
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    result
}
