//! A real full disk: `railnoise run` into a small tmpfs. Needs the right to mount (root, as in
//! CI); skips otherwise. The mount is removed when the test ends, also when it fails.
#![cfg(target_os = "linux")]

mod common;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use common::{listing, railnoise};

/// A tmpfs mounted for the life of the value.
struct Tmpfs {
    path: PathBuf,
}

impl Tmpfs {
    /// Mounts a tmpfs of `size` (as `mount` reads it, "16m") at `path`, or `None` if not allowed.
    fn mount(path: &Path, size: &str) -> Option<Tmpfs> {
        let status = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(path)
            .stderr(std::process::Stdio::null())
            .status()
            .ok()?;
        status.success().then(|| Tmpfs {
            path: path.to_path_buf(),
        })
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.path).status();
    }
}

/// Fills the file system of `dir` to the last byte, then frees `free` bytes.
fn fill_leaving(dir: &Path, free: u64) {
    let path = dir.join("filler");
    let mut filler = fs::File::create(&path).unwrap();
    let chunk = vec![0u8; 1 << 20];
    while filler.write_all(&chunk).is_ok() {}
    let length = fs::metadata(&path).unwrap().len();
    filler.set_len(length.saturating_sub(free)).unwrap();
}

#[test]
fn a_run_on_a_full_disk_leaves_the_previous_outputs_as_they_were() {
    // The reference run writes about 4.3 MB; 2 MB free stops it inside time_history.csv.
    let dir = tempfile::tempdir().unwrap();
    let Some(disk) = Tmpfs::mount(dir.path(), "16m") else {
        eprintln!("skipped: cannot mount a tmpfs here (needs root)");
        return;
    };
    let first = railnoise(&["run", "--out", "out"], &disk.path);
    assert!(first.status.success(), "{first:?}");
    fill_leaving(&disk.path, 2 << 20);
    let before = listing(&disk.path);
    for out in ["out", "fresh"] {
        let output = railnoise(&["run", "--out", out], &disk.path);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("No space left on device"), "{stderr}");
        assert_eq!(listing(&disk.path), before, "--out {out}");
    }
}
