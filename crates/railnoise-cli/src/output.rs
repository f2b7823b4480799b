//! Output files: all of a command's outputs appear together, or none do.
//!
//! Everything a command writes is first built in memory, then [`Outputs::write`] makes it
//! appear in `--out` in one of two ways, both of which leave the previous outputs exactly as
//! they were when the command fails:
//!
//! - **`--out` does not exist yet**: the files are written into a fresh staging directory
//!   beside it (same parent, so the same file system), fsynced, and the staging directory is
//!   renamed to `--out` in one step. Missing parents of `--out` are created first and are left
//!   in place if the command then fails.
//! - **`--out` exists**: users point it at folders holding other things, so it is never swapped
//!   as a whole, and files this command does not write are kept, untouched (including, say, a
//!   `time_history.csv` of an earlier `run` that this one, with `--history none`, does not
//!   write). The staging directory is made *inside* `--out` (a hidden `.railnoise-staging-*`),
//!   so every rename stays on one file system even when `--out` is a mount point. Then:
//!   1. every target is checked first: one that is a directory is refused as an input error
//!      naming it, before anything is written;
//!   2. all new files are written into staging and fsynced — a full disk fails here, with
//!      `--out` unchanged;
//!   3. every file about to be replaced is kept in staging (a hard link, or a copy where the
//!      file system has none) — still with `--out` unchanged;
//!   4. each new file is renamed over its target, which replaces it atomically, so a reader
//!      never sees a partial file. Should a rename fail part-way, the files already replaced
//!      are restored from what step 3 kept and the new ones removed.
//!
//! The staging directory is removed on success and on failure. Every failure here is the
//! user's to fix (exit code 1: a path under a file, no permission, a full disk), so it is an
//! [`InputError`] naming the path.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

use anyhow::Result;

use crate::InputError;
use railnoise_plot::Figure;

/// Files to write, in memory until [`Outputs::write`].
#[derive(Debug)]
pub struct Outputs {
    files: Vec<(String, Vec<u8>)>,
    /// Whether figures are drawn ([`Outputs::add_figure_with`]); tables only, for a caller
    /// that wants the numbers (the Python package).
    figures: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs::new(true)
    }
}

/// Where the bytes of the output files go: the disk, or in tests a disk that fills up.
pub trait Sink {
    /// Creates the new file `path` holding `contents`.
    fn write_file(&mut self, path: &Path, contents: &[u8]) -> io::Result<()>;

    /// Puts the files written at `paths` on stable storage, all at once: each waits for the
    /// disk, and the waits overlap (a sweep's four files took 3–5 ms one by one, 1.8–2.7 ms
    /// together). A failure gives the index of its path.
    fn make_durable(&mut self, paths: &[PathBuf]) -> Result<(), (usize, io::Error)> {
        std::thread::scope(|scope| {
            let syncs: Vec<_> = (paths.iter())
                .map(|path| scope.spawn(move || fs::File::open(path)?.sync_all()))
                .collect();
            for (i, sync) in syncs.into_iter().enumerate() {
                let synced = sync
                    .join()
                    .unwrap_or_else(|_| Err(io::Error::other("flush failed")));
                synced.map_err(|e| (i, e))?;
            }
            Ok(())
        })
    }
}

/// The real file system.
#[derive(Debug)]
pub struct Disk;

impl Sink for Disk {
    fn write_file(&mut self, path: &Path, contents: &[u8]) -> io::Result<()> {
        fs::File::create_new(path)?.write_all(contents)
    }
}

impl Outputs {
    /// No files yet; `figures`: whether [`Outputs::add_figure_with`] draws its figures.
    pub fn new(figures: bool) -> Self {
        Outputs {
            files: Vec::new(),
            figures,
        }
    }

    /// The files, by name, in the order they were added.
    pub fn into_files(self) -> Vec<(String, Vec<u8>)> {
        self.files
    }

    /// Adds the figure `draw` makes, as [`Outputs::add_figure`], unless these outputs are
    /// tables only (then it is not drawn).
    ///
    /// # Errors
    /// The figure's.
    pub fn add_figure_with(
        &mut self,
        stem: &str,
        draw: impl FnOnce() -> Result<Figure>,
    ) -> Result<()> {
        if self.figures {
            self.add_figure(stem, draw()?);
        }
        Ok(())
    }

    /// Writes the files into `directory` ([`Outputs::write`]), then prints `report` and a
    /// `wrote …` line for each file.
    ///
    /// # Errors
    /// As [`Outputs::write`]; nothing is printed then.
    pub fn write_and_report(
        self,
        directory: &Path,
        report: impl IntoIterator<Item = String>,
    ) -> Result<()> {
        let written = self.write(directory)?;
        report.into_iter().for_each(crate::say);
        for path in written {
            crate::say(format!("wrote {}", path.display()));
        }
        Ok(())
    }

    /// Adds a file; `name` is a plain file name, without a directory.
    pub fn add(&mut self, name: &str, contents: impl Into<Vec<u8>>) {
        debug_assert!(!name.contains(std::path::is_separator) && !name.starts_with('.'));
        self.files.push((name.to_string(), contents.into()));
    }

    /// Adds a figure as `<stem>.svg` and `<stem>.png`.
    pub fn add_figure(&mut self, stem: &str, figure: Figure) {
        self.add(&format!("{stem}.svg"), figure.svg);
        self.add(&format!("{stem}.png"), figure.png);
    }

    /// Writes every file into `directory` (created if needed), all or none (see the module
    /// documentation), and returns their paths. Every failure is an [`InputError`].
    pub fn write(self, directory: &Path) -> Result<Vec<PathBuf>> {
        self.write_with(directory, &mut Disk)
    }

    /// [`Outputs::write`], with the bytes of each file going through `sink`.
    pub fn write_with(self, directory: &Path, sink: &mut impl Sink) -> Result<Vec<PathBuf>> {
        for (name, contents) in &self.files {
            check_finite(name, contents)?;
        }
        let exists = check_directory(directory)?;
        for (name, _) in &self.files {
            check_target(&directory.join(name))?;
        }
        let staging = Staging::create(directory, exists)?;
        for (name, contents) in &self.files {
            sink.write_file(&staging.path.join(name), contents)
                .map_err(|e| failed("writing", &directory.join(name), e))?;
        }
        let staged: Vec<PathBuf> = (self.files.iter())
            .map(|(name, _)| staging.path.join(name))
            .collect();
        sink.make_durable(&staged)
            .map_err(|(i, e)| failed("writing", &directory.join(&self.files[i].0), e))?;
        sync_directory(&staging.path).map_err(|e| failed("writing", directory, e))?;
        let names: Vec<&str> = self.files.iter().map(|(name, _)| name.as_str()).collect();
        // The directory whose entries changed: `--out`, or for a new `--out` its parent.
        let changed = if exists {
            move_in(&staging.path, directory, &names)?;
            directory.to_path_buf()
        } else {
            fs::rename(&staging.path, directory).map_err(|e| failed("creating", directory, e))?;
            staging
                .path
                .parent()
                .map_or_else(|| directory.into(), Path::to_path_buf)
        };
        // The files are whole and in place; a failure to flush the directory entries cannot
        // be undone by removing them, so it is not reported.
        let _ = sync_directory(&changed);
        Ok(names.iter().map(|name| directory.join(name)).collect())
    }
}

/// An I/O failure on an output path: the user's environment, so an [`InputError`].
fn failed(doing: &str, path: &Path, error: io::Error) -> anyhow::Error {
    InputError(format!("{doing} {}: {error}", path.display())).into()
}

/// Whether `directory` exists; an error if it is something other than a directory.
fn check_directory(directory: &Path) -> Result<bool> {
    match fs::metadata(directory) {
        Ok(metadata) if metadata.is_dir() => Ok(true),
        Ok(_) => Err(InputError(format!(
            "the output directory {} is not a directory",
            directory.display()
        ))
        .into()),
        Err(error) if error.kind() == io::ErrorKind::NotFound => Ok(false),
        Err(error) => Err(failed("using the output directory", directory, error)),
    }
}

/// Refuses a target that a rename cannot replace: a directory (a symbolic link is replaced
/// itself, not what it points to).
fn check_target(target: &Path) -> Result<()> {
    match fs::symlink_metadata(target) {
        Ok(metadata) if metadata.is_dir() => Err(InputError(format!(
            "{} is a directory, where an output file is to be written; move or remove it",
            target.display()
        ))
        .into()),
        _ => Ok(()),
    }
}

/// Flushes a directory's entries (new names, renames) to stable storage.
fn sync_directory(directory: &Path) -> io::Result<()> {
    fs::File::open(directory)?.sync_all()
}

/// A fresh directory for a command's outputs, removed with everything in it when dropped
/// (after a whole-directory rename it no longer exists, and there is nothing to remove).
struct Staging {
    path: PathBuf,
}

impl Staging {
    /// Inside `directory` if it exists, otherwise beside it (its parents created).
    fn create(directory: &Path, exists: bool) -> Result<Staging> {
        let (parent, prefix) = if exists {
            (directory.to_path_buf(), ".railnoise-staging".to_string())
        } else {
            let parent = match directory.parent() {
                Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
                _ => PathBuf::from("."),
            };
            fs::create_dir_all(&parent)
                .map_err(|e| failed("creating the output directory", directory, e))?;
            let name = directory.file_name().unwrap_or_default().to_string_lossy();
            (parent, format!(".{name}.railnoise-staging"))
        };
        static COUNTER: AtomicU32 = AtomicU32::new(0);
        loop {
            let count = COUNTER.fetch_add(1, Ordering::Relaxed);
            let path = parent.join(format!("{prefix}-{}-{count}", std::process::id()));
            match fs::create_dir(&path) {
                Ok(()) => return Ok(Staging { path }),
                Err(error) if error.kind() == io::ErrorKind::AlreadyExists => continue,
                Err(error) => return Err(failed("writing into", directory, error)),
            }
        }
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.path);
    }
}

/// Renames the staged files `names` over their targets in `directory`, restoring the
/// replaced ones if a rename fails part-way.
fn move_in(staging: &Path, directory: &Path, names: &[&str]) -> Result<()> {
    let previous = staging.join(".previous");
    fs::create_dir(&previous).map_err(|e| failed("writing into", directory, e))?;
    for name in names {
        let target = directory.join(name);
        if fs::symlink_metadata(&target).is_ok() {
            keep(&target, &previous.join(name)).map_err(|e| failed("replacing", &target, e))?;
        }
    }
    for (done, name) in names.iter().enumerate() {
        let target = directory.join(name);
        if let Err(error) = fs::rename(staging.join(name), &target) {
            roll_back(&names[..done], &previous, directory);
            return Err(failed("replacing", &target, error));
        }
    }
    Ok(())
}

/// Keeps `target` as `kept`, leaving `target` itself as it is.
fn keep(target: &Path, kept: &Path) -> io::Result<()> {
    fs::hard_link(target, kept).or_else(|_| fs::copy(target, kept).map(|_| ()))
}

/// Undoes the renames of `installed`: each file that replaced one is swapped back for what
/// `previous` kept of it, and each that was new is removed.
fn roll_back(installed: &[&str], previous: &Path, directory: &Path) {
    for name in installed.iter().rev() {
        let target = directory.join(name);
        let kept = previous.join(name);
        let _ = if fs::symlink_metadata(&kept).is_ok() {
            fs::rename(&kept, &target)
        } else {
            fs::remove_file(&target)
        };
    }
}

/// Refuses a table holding a non-finite number: no output may, and one that would comes from
/// inputs beyond what the model can represent (JSON writes such values as null already).
///
/// Such a cell spells `inf`, `infinity` or `NaN` (in any case, signed or not), so a table
/// without the letters `inf` or `nan` in a row anywhere holds none, and only a table with
/// them is parsed cell by cell: parsing every one of a sweep's 10⁵ numbers took a twentieth
/// of a 240-point sweep on two cores.
fn check_finite(name: &str, contents: &[u8]) -> Result<()> {
    if !name.ends_with(".csv") || !spells_inf_or_nan(contents) {
        return Ok(());
    }
    let mut reader = csv::Reader::from_reader(contents);
    let header = reader.headers().cloned().unwrap_or_default();
    for (row, record) in reader.records().enumerate() {
        let Ok(record) = record else { continue };
        for (column, cell) in record.iter().enumerate() {
            if cell.parse::<f64>().is_ok_and(|v| !v.is_finite()) {
                return Err(InputError(format!(
                    "{name}, row {}, column {}: {cell}; the inputs lead beyond the numbers the \
                     model can represent (nothing was written): check the values that feed it",
                    row + 1,
                    header.get(column).unwrap_or("?")
                ))
                .into());
            }
        }
    }
    Ok(())
}

/// Whether `text` holds `inf` or `nan` in any case: both have an `n`, which is looked for
/// first.
fn spells_inf_or_nan(text: &[u8]) -> bool {
    let spells = |at: usize, word: &[u8; 3]| {
        text.get(at..at + 3)
            .is_some_and(|w| w.iter().zip(word).all(|(a, b)| a | 0x20 == *b))
    };
    (0..text.len())
        .any(|p| text[p] | 0x20 == b'n' && ((p >= 1 && spells(p - 1, b"inf")) || spells(p, b"nan")))
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    #[test]
    fn the_files_are_made_durable_together_and_a_failure_names_its_file() {
        let dir = tempfile::tempdir().unwrap();
        let paths: Vec<PathBuf> = ["a.csv", "b.csv", "c.svg"]
            .iter()
            .map(|name| dir.path().join(name))
            .collect();
        for path in [&paths[0], &paths[2]] {
            Disk.write_file(path, b"1,2\n").unwrap();
        }
        // b.csv was never written: its flush fails, and says which it was.
        let (at, error) = Disk.make_durable(&paths).unwrap_err();
        assert_eq!((at, error.kind()), (1, io::ErrorKind::NotFound));
        assert!(Disk
            .make_durable(&[paths[0].clone(), paths[2].clone()])
            .is_ok());
    }

    #[test]
    fn a_table_with_an_infinite_number_is_refused_and_names_its_cell() {
        let table = b"frequency_hz,fit_abs_m_per_n\n10,1e-9\n20,inf\n";
        let err = check_finite("track_receptance.csv", table)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("track_receptance.csv, row 2, column fit_abs_m_per_n: inf"),
            "{err}"
        );
        assert!(
            check_finite("x.csv", b"a,b\n1,\n2,3e300\n").is_ok(),
            "empty and huge are finite"
        );
        assert!(check_finite("x.csv", b"a\nNaN\n").is_err());
        // Words with the letters are parsed, and are finite if they are not numbers.
        assert!(check_finite("x.csv", b"defect,v\ninfill,1\nbanana,2\n").is_ok());
        let err = check_finite("x.csv", b"defect,v\nnew-flat,1\nnew-flat,-INF\n").unwrap_err();
        assert!(
            err.to_string().contains("x.csv, row 2, column v: -INF"),
            "{err}"
        );
        assert!(check_finite("x.svg", b"inf").is_ok());
    }

    /// Every path under `root` with its contents (`None` for a directory).
    fn listing(root: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
        let mut found = BTreeMap::new();
        let mut pending = vec![root.to_path_buf()];
        while let Some(dir) = pending.pop() {
            for entry in fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                let relative = path.strip_prefix(root).unwrap().to_path_buf();
                if path.is_dir() {
                    found.insert(relative, None);
                    pending.push(path);
                } else {
                    found.insert(relative, Some(fs::read(&path).unwrap()));
                }
            }
        }
        found
    }

    /// A disk that fills up after `left` bytes: the file that crosses the limit is left
    /// partly written, as on a real full disk.
    struct Budget {
        left: usize,
    }

    impl Sink for Budget {
        fn write_file(&mut self, path: &Path, contents: &[u8]) -> io::Result<()> {
            let fits = contents.len().min(self.left);
            fs::write(path, &contents[..fits])?;
            self.left -= fits;
            if fits < contents.len() {
                return Err(io::Error::other("no space left on device"));
            }
            Ok(())
        }
    }

    /// Three outputs of 10 bytes each.
    fn three_files() -> Outputs {
        let mut outputs = Outputs::default();
        for name in ["a.csv", "b.svg", "c.png"] {
            outputs.add(name, name.repeat(2).into_bytes()[..10].to_vec());
        }
        outputs
    }

    #[test]
    fn a_figure_is_written_as_svg_and_png() {
        let dir = tempfile::tempdir().unwrap();
        let mut outputs = Outputs::default();
        outputs.add_figure(
            "plot",
            Figure {
                svg: "<svg/>".into(),
                png: vec![1, 2, 3],
            },
        );
        let written = outputs.write(dir.path()).unwrap();
        assert_eq!(
            written,
            [dir.path().join("plot.svg"), dir.path().join("plot.png")]
        );
        assert_eq!(fs::read(dir.path().join("plot.png")).unwrap(), [1, 2, 3]);
    }

    #[test]
    fn a_file_in_place_of_the_directory_is_an_input_error() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("file");
        fs::write(&file, "x").unwrap();
        let mut outputs = Outputs::default();
        outputs.add("a.csv", "1");
        let error = outputs.write(&file).unwrap_err();
        assert!(error.is::<InputError>(), "{error:#}");
        assert!(error.to_string().contains(&file.display().to_string()));
    }

    #[test]
    fn a_full_disk_anywhere_leaves_the_previous_outputs_as_they_were() {
        // Inside the first file, between files, inside the last, one byte short.
        for budget in [0, 4, 10, 15, 20, 25, 29] {
            let parent = tempfile::tempdir().unwrap();
            let out = parent.path().join("out");
            fs::create_dir(&out).unwrap();
            fs::write(out.join("a.csv"), "old a").unwrap();
            fs::write(out.join("c.png"), "old c").unwrap();
            fs::write(out.join("notes.txt"), "the user's").unwrap();
            let before = listing(parent.path());
            let error = three_files()
                .write_with(&out, &mut Budget { left: budget })
                .unwrap_err();
            assert!(error.is::<InputError>(), "{budget}: {error:#}");
            assert!(error.to_string().contains("no space"), "{error:#}");
            assert_eq!(listing(parent.path()), before, "after {budget} bytes");
        }
    }

    #[test]
    fn a_full_disk_with_no_previous_outputs_leaves_no_directory() {
        for budget in [0, 10, 25] {
            let parent = tempfile::tempdir().unwrap();
            let out = parent.path().join("new/out");
            let error = three_files()
                .write_with(&out, &mut Budget { left: budget })
                .unwrap_err();
            assert!(error.is::<InputError>(), "{error:#}");
            // The missing parent is created (and kept); nothing is inside it.
            assert_eq!(listing(&parent.path().join("new")), BTreeMap::new());
        }
    }

    #[test]
    fn enough_space_replaces_the_outputs_and_keeps_other_files() {
        let parent = tempfile::tempdir().unwrap();
        let out = parent.path().join("out");
        fs::create_dir(&out).unwrap();
        fs::write(out.join("a.csv"), "old a").unwrap();
        fs::write(out.join("notes.txt"), "the user's").unwrap();
        three_files()
            .write_with(&out, &mut Budget { left: 30 })
            .unwrap();
        let after = listing(parent.path());
        let names: Vec<_> = after.keys().map(|p| p.display().to_string()).collect();
        assert_eq!(
            names,
            [
                "out",
                "out/a.csv",
                "out/b.svg",
                "out/c.png",
                "out/notes.txt"
            ]
        );
        assert_eq!(fs::read(out.join("a.csv")).unwrap(), b"a.csva.csv");
        assert_eq!(fs::read(out.join("notes.txt")).unwrap(), b"the user's");
    }

    #[test]
    fn a_directory_named_like_an_output_is_refused_before_anything_is_written() {
        let parent = tempfile::tempdir().unwrap();
        let out = parent.path().join("out");
        fs::create_dir_all(out.join("b.svg")).unwrap();
        fs::write(out.join("b.svg/inside"), "x").unwrap();
        fs::write(out.join("a.csv"), "old a").unwrap();
        let before = listing(parent.path());
        let error = three_files().write(&out).unwrap_err();
        assert!(error.is::<InputError>(), "{error:#}");
        let message = error.to_string();
        assert!(message.contains(&out.join("b.svg").display().to_string()));
        assert!(message.contains("is a directory"), "{message}");
        assert_eq!(listing(parent.path()), before);
    }

    #[test]
    fn a_rollback_restores_the_replaced_files_and_removes_the_new_ones() {
        let dir = tempfile::tempdir().unwrap();
        let (out, previous) = (dir.path().join("out"), dir.path().join("previous"));
        fs::create_dir(&out).unwrap();
        fs::create_dir(&previous).unwrap();
        // As after `move_in` replaced a.csv and added b.svg, then failed on c.png.
        fs::write(out.join("a.csv"), "new a").unwrap();
        fs::write(previous.join("a.csv"), "old a").unwrap();
        fs::write(out.join("b.svg"), "new b").unwrap();
        fs::write(out.join("c.png"), "old c").unwrap();
        roll_back(&["a.csv", "b.svg"], &previous, &out);
        let names: Vec<_> = listing(&out).into_iter().collect();
        assert_eq!(
            names,
            [
                (PathBuf::from("a.csv"), Some(b"old a".to_vec())),
                (PathBuf::from("c.png"), Some(b"old c".to_vec())),
            ]
        );
    }
}
