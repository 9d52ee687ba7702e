//! Atomic file output: everything engage writes goes to a temporary file in the target's
//! directory and is renamed into place only when complete, so a killed run leaves either
//! the old file or the new one, never half of one. Outputs get the permissions the umask
//! allows (as any file a user creates), and the temporary files of runs that were killed
//! are removed by the next run that writes in the same directory.

use std::collections::HashSet;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, SystemTime};

/// Temporary files of another machine (or named without a process) older than this are
/// taken for the leftovers of a killed run.
const STALE_AFTER: Duration = Duration::from_secs(24 * 3600);

/// This machine's name, as temporary file names carry it.
fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|h| h.trim().replace(['-', '/'], "_"))
        .ok()
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "host".into())
}

/// Whether process `pid` of this machine is still running (`None`: cannot tell).
fn alive(pid: u32) -> Option<bool> {
    let proc = Path::new("/proc");
    proc.join("self")
        .exists()
        .then(|| proc.join(pid.to_string()).exists())
}

/// Whether `name` is a temporary file of an engage run that can no longer finish it.
fn is_stale(name: &str, modified: Option<SystemTime>, this_host: &str) -> bool {
    let Some(rest) = name.strip_prefix(".engage-") else {
        return false;
    };
    if !name.ends_with(".part") {
        return false;
    }
    let old = modified
        .and_then(|m| m.elapsed().ok())
        .is_some_and(|age| age > STALE_AFTER);
    let mut parts = rest.rsplitn(3, '-');
    let (_random, pid, host) = (parts.next(), parts.next(), parts.next());
    match (host, pid.and_then(|p| p.parse::<u32>().ok())) {
        (Some(h), Some(pid)) if h == this_host => {
            pid != std::process::id() && alive(pid).map_or(old, |a| !a)
        }
        _ => old,
    }
}

/// Removes the stale temporary files of `dir`, once per directory and process.
pub fn remove_stale_temporaries(dir: &Path) {
    static DONE: Mutex<Option<HashSet<PathBuf>>> = Mutex::new(None);
    {
        let mut done = DONE.lock().unwrap_or_else(|e| e.into_inner());
        if !done
            .get_or_insert_with(HashSet::new)
            .insert(dir.to_path_buf())
        {
            return;
        }
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let this_host = host();
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let modified = e.metadata().ok().and_then(|m| m.modified().ok());
        if is_stale(&name, modified, &this_host) && std::fs::remove_file(e.path()).is_ok() {
            tracing::info!(
                "removed {}, left by a run that was stopped",
                e.path().display()
            );
        }
    }
}

/// A temporary file in `dir` ending in `suffix`, named after this machine and process, with
/// the permissions the umask allows; stale ones of earlier runs are removed first.
pub fn temp_in(dir: &Path, suffix: &str) -> std::io::Result<tempfile::NamedTempFile> {
    std::fs::create_dir_all(dir)?;
    remove_stale_temporaries(dir);
    let prefix = format!(".engage-{}-{}-", host(), std::process::id());
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // the mode given to open(2); the umask then takes away what the user asked for
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b.tempfile_in(dir)
}

/// Whether `a` and `b` name the same existing file.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        #[cfg(unix)]
        (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
        #[cfg(not(unix))]
        (Ok(_), Ok(_)) => {
            matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y)
        }
        _ => false,
    }
}

/// Refuses an output `out` that is one of `inputs` (a file, or a file directly inside an
/// input directory), so that no command writes over what it reads.
pub fn check_not_input(out: &Path, inputs: &[&Path]) -> std::io::Result<()> {
    if !out.exists() {
        return Ok(());
    }
    for input in inputs {
        let hit = if input.is_dir() {
            same_file(out, input)
                || std::fs::read_dir(input)
                    .map(|rd| rd.flatten().any(|e| same_file(out, &e.path())))
                    .unwrap_or(false)
        } else {
            same_file(out, input)
        };
        if hit {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!(
                    "{} is one of the inputs ({}); give another output",
                    out.display(),
                    input.display()
                ),
            ));
        }
    }
    Ok(())
}

/// Writes `path` through `fill`, atomically.
pub fn write_atomic<F>(path: &Path, fill: F) -> std::io::Result<()>
where
    F: FnOnce(&mut BufWriter<&std::fs::File>) -> std::io::Result<()>,
{
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let tmp = temp_in(dir, ".part")?;
    {
        let mut w = BufWriter::new(tmp.as_file());
        fill(&mut w)?;
        w.flush()?;
    }
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}

/// Writes `bytes` to `path`, atomically.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}

/// A temporary path next to `path` that a writer can fill and [`finish_atomic`] renames.
pub fn temp_beside(path: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    temp_in(dir, ".part")
}

/// Moves a finished temporary file into place.
pub fn finish_atomic(tmp: tempfile::NamedTempFile, path: &Path) -> std::io::Result<()> {
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn failed_fill_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.txt");
        let r = super::write_atomic(&p, |_| Err(std::io::Error::other("boom")));
        assert!(r.is_err());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
        super::write_bytes_atomic(&p, b"ok").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"ok");
    }

    #[test]
    fn an_output_that_is_an_input_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let rec = dir.path().join("recordings");
        std::fs::create_dir(&rec).unwrap();
        let a = rec.join("s01.mcap");
        std::fs::write(&a, b"x").unwrap();
        let t = dir.path().join("t.csv");
        std::fs::write(&t, b"a\n1\n").unwrap();
        let via_dots = dir.path().join("recordings/../t.csv");
        assert!(super::check_not_input(&via_dots, &[t.as_path()]).is_err());
        let e = super::check_not_input(&a, &[t.as_path(), rec.as_path()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s01.mcap") && e.contains("is one of the inputs"),
            "{e}"
        );
        assert!(
            super::check_not_input(&dir.path().join("new.csv"), &[t.as_path(), rec.as_path()])
                .is_ok()
        );
        assert!(super::check_not_input(&t, &[a.as_path()]).is_ok());
    }

    #[cfg(unix)]
    #[test]
    fn outputs_get_the_mode_the_umask_allows() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.csv");
        super::write_bytes_atomic(&p, b"x").unwrap();
        let mode = std::fs::metadata(&p).unwrap().permissions().mode() & 0o777;
        // the test runner's umask is 022 or 002, never one that leaves only the owner
        assert!(mode & 0o044 == 0o044, "mode {mode:o}");
        assert_eq!(mode & 0o111, 0);
    }

    #[test]
    fn temporaries_of_dead_runs_are_removed_and_live_ones_kept() {
        let dir = tempfile::tempdir().unwrap();
        let host = super::host();
        // pid 0 is never a process that can write files; our own pid is alive
        let dead = dir
            .path()
            .join(format!(".engage-{host}-4194304-AbCdEf.part"));
        let live = dir.path().join(format!(
            ".engage-{host}-{}-XyZ123.mcap.part",
            std::process::id()
        ));
        let other = dir.path().join(".engage-otherhost-12-QwErTy.part");
        let foreign = dir.path().join("notes.part");
        for p in [&dead, &live, &other, &foreign] {
            std::fs::write(p, b"half").unwrap();
        }
        super::write_bytes_atomic(&dir.path().join("out.txt"), b"ok").unwrap();
        assert!(!dead.exists());
        assert!(live.exists() && other.exists() && foreign.exists());
        assert!(super::is_stale(
            ".engage-otherhost-12-QwErTy.part",
            Some(std::time::SystemTime::now() - std::time::Duration::from_secs(90_000)),
            &host
        ));
    }
}
