//! Files named by String parameters: one policy for every FMU
//! (docs/ARCHITECTURE.md §5.6).
//!
//! An FMU runs inside someone else's process, and the files its parameters
//! name often come from elsewhere (SSP parameter sets, scenario files
//! shared between teams). Whatever a parameter names, the FMU:
//!
//! * reads only what the parameter may name ([`Reach`]): a path inside the
//!   FMU's resources (relative, no `..`, and no symbolic link that leads
//!   out of them), or, where the model says so in its description, an
//!   absolute path too;
//! * reads only regular files: a device (`/dev/zero`), a FIFO, a socket or
//!   a directory is refused by its type before anything is read, and a
//!   FIFO is opened without blocking, so that its type can be checked on
//!   the open handle;
//! * reads at most [`FileParameter::max_bytes`]: a size the file system
//!   reports above the bound is refused before the read, and the read
//!   itself stops at the bound + 1 byte, so that a file that lies about its
//!   size (`/proc`) or grows while it is read is refused too, within the
//!   bound's memory;
//! * never quotes the file's contents in a message: the messages of this
//!   module name the parameter, its value, the bound and the size seen. The
//!   parsers that read the bytes quote a contents only after the file has
//!   shown it is of the expected kind, and then only through [`excerpt`]
//!   (short, control characters escaped).

use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// What a file parameter may name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    /// A relative path inside the FMU's resources, without `..`; a symbolic
    /// link inside them that leads out is refused.
    Resources,
    /// As [`Reach::Resources`], or an absolute path anywhere (the model
    /// documents that it accepts one).
    ResourcesOrAbsolute,
}

/// One kind of file a String parameter names, and its bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FileParameter {
    /// The parameter's name, as in the modelDescription.
    pub parameter: &'static str,
    /// What the file is, for messages ("load map", "schedule").
    pub what: &'static str,
    /// What the parameter may name.
    pub reach: Reach,
    /// The largest file read \[bytes\].
    pub max_bytes: u64,
}

/// `n` bytes in words: "67108864 bytes (64 MiB)".
fn bytes_text(n: u64) -> String {
    if n >= 1 << 20 && n & ((1 << 20) - 1) == 0 {
        format!("{n} bytes ({} MiB)", n >> 20)
    } else {
        format!("{n} bytes")
    }
}

/// The kind of a file that is not a regular file, for messages.
fn kind_of(t: std::fs::FileType) -> &'static str {
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_symlink() {
        return "a symbolic link";
    }
    "not a regular file"
}

impl FileParameter {
    /// The parameter and its value as messages name them:
    /// `schedule_file '/home/me/s.csv'` (the value escaped and cut at 200
    /// characters, so that a 10 kB value does not flood the log).
    pub fn named(&self, value: &str) -> String {
        format!("{} '{}'", self.parameter, excerpt_path(value))
    }

    /// Check the form of a value (the setter, and the restore of a
    /// serialized FMU state): non-empty, no NUL, no `..`, relative unless
    /// the reach allows an absolute path. Nothing is read.
    pub fn check_value(&self, value: &str) -> Result<(), String> {
        let p = Path::new(value);
        let absolute_ok = self.reach == Reach::ResourcesOrAbsolute;
        let dotdot = p.components().any(|c| matches!(c, Component::ParentDir));
        let bad = value.is_empty() || value.contains('\0') || (p.is_absolute() && !absolute_ok) || dotdot;
        // a Windows-style prefix (C:) on a relative path is not inside the resources either
        let prefixed = !p.is_absolute()
            && p.components()
                .any(|c| matches!(c, Component::Prefix(_) | Component::RootDir));
        if bad || prefixed {
            return Err(if absolute_ok {
                format!(
                    "'{}' must be an absolute path or a non-empty path inside the FMU's resources (relative, without '..')",
                    excerpt_path(value)
                )
            } else {
                format!(
                    "'{}' must be a non-empty path inside the FMU's resources (relative, without '..')",
                    excerpt_path(value)
                )
            });
        }
        Ok(())
    }

    /// The path `value` names: checked by [`FileParameter::check_value`];
    /// a relative one joined to `resources` and resolved, and refused when
    /// the resolved file is not inside the resolved resources (a symbolic
    /// link that leads out of them).
    pub fn resolve(&self, value: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
        self.check_value(value)
            .map_err(|e| format!("{}: {e}", self.parameter))?;
        let p = Path::new(value);
        if p.is_absolute() {
            return Ok(p.to_path_buf());
        }
        let Some(dir) = resources else {
            return Err(format!(
                "{}: names a file in the FMU's resources, but the importer gave no resource location{}",
                self.named(value),
                if self.reach == Reach::ResourcesOrAbsolute {
                    "; give an absolute path"
                } else {
                    ""
                }
            ));
        };
        let joined = dir.join(p);
        let root = std::fs::canonicalize(dir)
            .map_err(|e| format!("{}: the FMU's resources cannot be resolved: {e}", self.named(value)))?;
        let real = std::fs::canonicalize(&joined).map_err(|e| format!("{}: cannot be read: {e}", self.named(value)))?;
        if !real.starts_with(&root) {
            return Err(format!(
                "{}: leads out of the FMU's resources (a symbolic link); a {} must be inside them{}",
                self.named(value),
                self.what,
                if self.reach == Reach::ResourcesOrAbsolute {
                    ", or be named by an absolute path"
                } else {
                    ""
                }
            ));
        }
        Ok(real)
    }

    /// Open the file `value` names ([`FileParameter::resolve`]) for a
    /// bounded read: a regular file whose reported size is within
    /// [`FileParameter::max_bytes`], by the policy of the module
    /// documentation. The message of an `Err` names the parameter, its
    /// value and the fault, never the file's contents.
    pub fn open(&self, value: &str, resources: Option<&Path>) -> Result<ParameterFile, String> {
        let path = self.resolve(value, resources)?;
        let fault = |why: String| format!("{}: {why}", self.named(value));
        // refused by type before it is opened (opening a FIFO could block,
        // opening a device could have effects)
        let meta = std::fs::metadata(&path).map_err(|e| fault(format!("cannot be read: {e}")))?;
        if !meta.file_type().is_file() {
            return Err(fault(format!(
                "is {}, not a regular file: refused before reading",
                kind_of(meta.file_type())
            )));
        }
        let file = open_no_block(&path).map_err(|e| fault(format!("cannot be read: {e}")))?;
        // the type again, of what was opened (it may have been replaced)
        let meta = file.metadata().map_err(|e| fault(format!("cannot be read: {e}")))?;
        if !meta.file_type().is_file() {
            return Err(fault(format!(
                "is {}, not a regular file: refused before reading",
                kind_of(meta.file_type())
            )));
        }
        if meta.len() > self.max_bytes {
            return Err(fault(format!(
                "is {}, more than the {} a {} may have: refused before reading",
                bytes_text(meta.len()),
                bytes_text(self.max_bytes),
                self.what
            )));
        }
        Ok(ParameterFile {
            kind: *self,
            named: self.named(value),
            file,
            reported: meta.len(),
            consumed: 0,
            exceeded: false,
        })
    }

    /// The whole file `value` names ([`FileParameter::open`], then a read
    /// that stops at the bound + 1 byte).
    pub fn read(&self, value: &str, resources: Option<&Path>) -> Result<Vec<u8>, String> {
        let mut f = self.open(value, resources)?;
        let reported = f.reported;
        bounded_read(&mut f, reported, self.max_bytes).map_err(|e| f.io_fault(&e))
    }

    /// [`FileParameter::read`] as UTF-8 text; a file that is not is refused
    /// with the byte offset of the first invalid byte, not its contents.
    pub fn read_text(&self, value: &str, resources: Option<&Path>) -> Result<String, String> {
        let bytes = self.read(value, resources)?;
        String::from_utf8(bytes).map_err(|e| {
            format!(
                "{}: is not UTF-8 text (an invalid byte at offset {}): not a {}",
                self.named(value),
                e.utf8_error().valid_up_to(),
                self.what
            )
        })
    }
}

/// A file named by a parameter, open for reading: a [`Read`] that fails
/// once it would deliver more than the parameter's bound (the reported
/// size is not trusted), for parsers that read as they go and so hold no
/// more of a wrong file than they need to refuse it.
#[derive(Debug)]
pub struct ParameterFile {
    kind: FileParameter,
    named: String,
    file: std::fs::File,
    reported: u64,
    consumed: u64,
    exceeded: bool,
}

impl ParameterFile {
    /// The size the file system reported when the file was opened
    /// \[bytes\] (0 for a `/proc` file, whatever it holds).
    pub fn reported_len(&self) -> u64 {
        self.reported
    }

    /// The bytes read so far.
    pub fn consumed(&self) -> u64 {
        self.consumed
    }

    /// Whether a read failed because the file holds more than the bound.
    pub fn exceeded(&self) -> bool {
        self.exceeded
    }

    /// A message about this file: `parameter 'value': why`.
    pub fn fault(&self, why: &str) -> String {
        format!("{}: {why}", self.named)
    }

    /// The message for an error of this reader's `read`.
    pub fn io_fault(&self, e: &std::io::Error) -> String {
        if self.exceeded {
            self.fault(&self.exceeded_text())
        } else if e.kind() == std::io::ErrorKind::Interrupted {
            self.fault("cannot be read: interrupted")
        } else {
            self.fault(&e.to_string())
        }
    }
}

impl ParameterFile {
    /// Why the bound stopped the read, in words ("holds more than …").
    fn exceeded_text(&self) -> String {
        format!(
            "holds more than the {} a {} may have (its size was reported as {}; the read stopped at {}): refused",
            bytes_text(self.kind.max_bytes),
            self.kind.what,
            bytes_text(self.reported),
            bytes_text(self.consumed)
        )
    }
}

/// The reader's errors carry their own words (an error of the bound says
/// so, with the figures), so that a parser that sees only the
/// `std::io::Error` can report it: `format!("{origin}: {e}")`.
impl Read for ParameterFile {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if self.exceeded {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                self.exceeded_text(),
            ));
        }
        // one byte past the bound is allowed through to this counter, so
        // that "exactly the bound" and "more" are told apart
        let room = self.kind.max_bytes.saturating_add(1) - self.consumed;
        let want = (buf.len() as u64).min(room) as usize;
        let n = self
            .file
            .read(&mut buf[..want])
            .map_err(|e| std::io::Error::new(e.kind(), format!("cannot be read: {e}")))?;
        self.consumed += n as u64;
        if self.consumed > self.kind.max_bytes {
            self.exceeded = true;
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                self.exceeded_text(),
            ));
        }
        Ok(n)
    }
}

/// Open for reading without blocking on a FIFO (the type is then checked
/// on the handle) and without a controlling terminal.
fn open_no_block(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY);
    }
    o.open(path)
}

/// Read to the end, at most `bound` bytes (the reader fails past them).
/// The buffer starts at the reported size (+1, to see the end) and grows
/// by doubling, never past `bound + 1`, so that a file that lies about its
/// size costs at most about twice the bound while the last growth copies.
fn bounded_read(file: &mut impl Read, reported: u64, bound: u64) -> std::io::Result<Vec<u8>> {
    let oom = |_| std::io::Error::new(std::io::ErrorKind::OutOfMemory, "out of memory");
    let limit = bound.saturating_add(1);
    let first = reported.saturating_add(1).max(4096).min(limit);
    let mut buf: Vec<u8> = Vec::new();
    buf.try_reserve_exact(first as usize).map_err(oom)?;
    loop {
        let len = buf.len() as u64;
        if len >= limit {
            return Ok(buf);
        }
        if buf.len() == buf.capacity() {
            let grow = (buf.capacity() as u64).min(limit - len).max(1);
            buf.try_reserve_exact(grow as usize).map_err(oom)?;
        }
        let end = (buf.capacity() as u64).min(limit) as usize;
        let start = buf.len();
        buf.resize(end, 0);
        match file.read(&mut buf[start..]) {
            Ok(0) => {
                buf.truncate(start);
                return Ok(buf);
            }
            Ok(n) => buf.truncate(start + n),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => buf.truncate(start),
            Err(e) => return Err(e),
        }
    }
}

/// The longest excerpt of a file's contents a message quotes \[chars\].
pub const EXCERPT_CHARS: usize = 24;

/// A short, printable excerpt of `text` for a message: at most
/// [`EXCERPT_CHARS`] characters, control characters (and quotes, and
/// backslashes) escaped, `…` when cut. Only for contents of a file that has
/// already shown it is of the expected kind.
pub fn excerpt(text: &str) -> String {
    escaped(text, EXCERPT_CHARS)
}

/// A parameter's value in a message: a path the user gave, escaped and cut
/// at 200 characters (a 10 kB value does not flood the log).
fn excerpt_path(value: &str) -> String {
    escaped(value, 200)
}

fn escaped(text: &str, max: usize) -> String {
    let mut out = String::new();
    for (n, c) in text.chars().enumerate() {
        if n == max {
            out.push('…');
            break;
        }
        if c.is_control() || c == '\'' || c == '\\' || c == '"' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const KIND: FileParameter = FileParameter {
        parameter: "data_file",
        what: "data file",
        reach: Reach::Resources,
        max_bytes: 1 << 20,
    };
    const OUTSIDE: FileParameter = FileParameter {
        reach: Reach::ResourcesOrAbsolute,
        ..KIND
    };

    #[test]
    fn the_form_of_a_value_follows_the_reach() {
        for bad in ["", "../x", "a/../../b", "..", "/etc/passwd", "a\0b"] {
            assert!(KIND.check_value(bad).is_err(), "{bad:?}");
        }
        for good in ["x.csv", "./x.csv", "sub/x.csv"] {
            assert!(KIND.check_value(good).is_ok(), "{good:?}");
            assert!(OUTSIDE.check_value(good).is_ok(), "{good:?}");
        }
        assert!(OUTSIDE.check_value("/tmp/x.csv").is_ok());
        assert!(OUTSIDE.check_value("/tmp/../x.csv").is_err());
        assert!(OUTSIDE.check_value("").is_err());
    }

    #[test]
    fn a_regular_file_within_the_bound_is_read_whole() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("x.bin"), vec![7u8; 5000]).unwrap();
        assert_eq!(KIND.read("x.bin", Some(d.path())).unwrap(), vec![7u8; 5000]);
        std::fs::write(d.path().join("e.bin"), b"").unwrap();
        assert_eq!(KIND.read("e.bin", Some(d.path())).unwrap(), b"");
        // exactly at the bound
        std::fs::write(d.path().join("b.bin"), vec![1u8; 1 << 20]).unwrap();
        assert_eq!(KIND.read("b.bin", Some(d.path())).unwrap().len(), 1 << 20);
        let e = KIND.read("missing.bin", Some(d.path())).unwrap_err();
        assert!(e.starts_with("data_file 'missing.bin': cannot be read"), "{e}");
    }

    #[test]
    fn the_bounded_read_stops_one_byte_past_the_bound_whatever_the_reported_size() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("big.bin");
        std::fs::write(&p, vec![0u8; 3 << 20]).unwrap();
        // a size reported as 0 (as /proc reports) still stops at the bound + 1
        let got = bounded_read(&mut std::fs::File::open(&p).unwrap(), 0, 1 << 20).unwrap();
        assert_eq!(got.len(), (1 << 20) + 1);
        assert!(
            got.capacity() <= (1 << 20) + 1,
            "the buffer never grows past the bound + 1"
        );
        let got = bounded_read(&mut std::fs::File::open(&p).unwrap(), 100, 10).unwrap();
        assert_eq!(got.len(), 11);
        // through the reader of a parameter: the size is reported honestly
        // here, so the open refuses it; a file that grows after the open is
        // refused by the read
        let d2 = tempfile::tempdir().unwrap();
        std::fs::write(d2.path().join("g.bin"), vec![0u8; 1000]).unwrap();
        let mut f = KIND.open("g.bin", Some(d2.path())).unwrap();
        std::fs::write(d2.path().join("g.bin"), vec![0u8; 3 << 20]).unwrap();
        let mut sink = Vec::new();
        let e = std::io::copy(&mut f, &mut sink).unwrap_err();
        assert!(f.exceeded() && sink.len() == 1 << 20, "{}", sink.len());
        let m = f.io_fault(&e);
        assert!(
            m.contains("holds more than the 1048576 bytes (1 MiB)") && m.contains("reported as 1000 bytes"),
            "{m}"
        );
    }

    #[test]
    fn an_oversized_file_is_refused_with_the_bound_and_the_size() {
        let d = tempfile::tempdir().unwrap();
        let f = std::fs::File::create(d.path().join("sparse.bin")).unwrap();
        f.set_len(1 << 40).unwrap();
        let e = KIND.read("sparse.bin", Some(d.path())).unwrap_err();
        assert!(
            e.contains("1099511627776 bytes (1048576 MiB)") && e.contains("1048576 bytes (1 MiB)"),
            "{e}"
        );
        assert!(e.contains("refused before reading"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn devices_fifos_and_directories_are_refused_by_their_type() {
        let d = tempfile::tempdir().unwrap();
        for (value, kind) in [
            ("/dev/zero", "a character device"),
            ("/dev/urandom", "a character device"),
        ] {
            let e = OUTSIDE.read(value, Some(d.path())).unwrap_err();
            assert!(e.contains(kind) && e.contains("refused before reading"), "{e}");
        }
        std::fs::create_dir(d.path().join("dir")).unwrap();
        let e = KIND.read("dir", Some(d.path())).unwrap_err();
        assert!(e.contains("a directory"), "{e}");
        let fifo = d.path().join("fifo");
        let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes()).unwrap();
        // SAFETY: a valid NUL-terminated path
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let e = KIND.read("fifo", Some(d.path())).unwrap_err();
        assert!(e.contains("a FIFO"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_out_of_the_resources_is_refused_one_inside_is_followed() {
        let outside = tempfile::tempdir().unwrap();
        std::fs::write(outside.path().join("secret.txt"), b"secret").unwrap();
        let d = tempfile::tempdir().unwrap();
        std::os::unix::fs::symlink(outside.path().join("secret.txt"), d.path().join("out.bin")).unwrap();
        let e = KIND.read("out.bin", Some(d.path())).unwrap_err();
        assert!(e.contains("leads out of the FMU's resources"), "{e}");
        let e = OUTSIDE.read("out.bin", Some(d.path())).unwrap_err();
        assert!(e.contains("or be named by an absolute path"), "{e}");
        std::fs::write(d.path().join("in.bin"), b"ok").unwrap();
        std::os::unix::fs::symlink(d.path().join("in.bin"), d.path().join("link.bin")).unwrap();
        assert_eq!(KIND.read("link.bin", Some(d.path())).unwrap(), b"ok");
    }

    #[test]
    fn a_relative_value_without_resources_says_so() {
        let e = KIND.read("x.bin", None).unwrap_err();
        assert!(e.contains("the importer gave no resource location"), "{e}");
        assert!(!e.contains("absolute"), "{e}");
        let e = OUTSIDE.read("x.bin", None).unwrap_err();
        assert!(e.contains("give an absolute path"), "{e}");
    }

    #[test]
    fn text_that_is_not_utf8_is_refused_by_offset() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("t.csv"), b"abc\xff\xfe").unwrap();
        let e = KIND.read_text("t.csv", Some(d.path())).unwrap_err();
        assert!(e.contains("offset 3"), "{e}");
    }

    #[test]
    fn an_excerpt_is_short_and_printable() {
        assert_eq!(excerpt("abc"), "abc");
        assert_eq!(excerpt("a\nb\x1b[31m'"), "a\\nb\\u{1b}[31m\\'");
        let long = "x".repeat(100);
        assert_eq!(excerpt(&long).chars().count(), EXCERPT_CHARS + 1);
        assert!(excerpt(&long).ends_with('…'));
    }
}
