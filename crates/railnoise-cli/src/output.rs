//! Output files, written whole or not at all.
//!
//! Everything a command writes is first built in memory. Each file is then written to a
//! temporary name in the output directory and renamed into place, so that a reader never sees
//! a half-written file and a failed command leaves the previous outputs as they were.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::InputError;
use railnoise_plot::Figure;

/// Files to write, in memory until [`Outputs::write`].
#[derive(Debug, Default)]
pub struct Outputs {
    files: Vec<(String, Vec<u8>)>,
}

impl Outputs {
    /// Adds a file.
    pub fn add(&mut self, name: &str, contents: impl Into<Vec<u8>>) {
        self.files.push((name.to_string(), contents.into()));
    }

    /// Adds a figure as `<stem>.svg` and `<stem>.png`.
    pub fn add_figure(&mut self, stem: &str, figure: Figure) {
        self.add(&format!("{stem}.svg"), figure.svg);
        self.add(&format!("{stem}.png"), figure.png);
    }

    /// Writes every file into `directory` (created if needed) and returns their paths.
    ///
    /// A `directory` that exists but is not a directory is the user's mistake, an
    /// [`InputError`].
    pub fn write(self, directory: &Path) -> Result<Vec<PathBuf>> {
        if directory.exists() && !directory.is_dir() {
            return Err(InputError(format!(
                "the output directory {} is not a directory",
                directory.display()
            ))
            .into());
        }
        fs::create_dir_all(directory)
            .with_context(|| format!("creating the output directory {}", directory.display()))?;
        let mut written = Vec::new();
        for (name, contents) in self.files {
            let path = directory.join(&name);
            write_atomically(&path, &contents)?;
            written.push(path);
        }
        Ok(written)
    }
}

fn write_atomically(path: &Path, contents: &[u8]) -> Result<()> {
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = (|| -> Result<()> {
        let mut file = fs::File::create(&temporary)?;
        file.write_all(contents)?;
        file.sync_all()?;
        fs::rename(&temporary, path)?;
        Ok(())
    })();
    if result.is_err() {
        let _ = fs::remove_file(&temporary);
    }
    result.with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
