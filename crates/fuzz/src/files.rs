//! Hostile files for the FMUs' file parameters (docs/ARCHITECTURE.md §5.6).
//!
//! The harness plants them in the extracted FMU's resources (and one
//! outside them) before the first case: devices, FIFOs and directories by
//! name, a sparse file far past any bound, symbolic links out of the
//! resources and to `/proc/self/environ` and `/dev/zero`, a file that grows
//! while the cases run, a file the process may not read, an empty file, and
//! files that hold a planted marker. The generator's String pool names
//! them (relative, and absolute through [`crate::generation::Text::Resource`]), so that
//! any String parameter that names a file meets them.
//!
//! The oracles: the log sink flags any log message that
//! carries the marker (planted here and, by the parent, in the child's
//! environment: [`MARKER_ENV`]); the harness measures each case's resident
//! size high-water mark ([`crate::process`]), and the parent its child's
//! ([`crate::campaign`]).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// The environment variable that carries the run's marker to a child: it
/// is then in the child's `/proc/self/environ` as well as in the files.
pub const MARKER_ENV: &str = "QFMU_FUZZ_MARKER";

/// The hostile files inside the resources, by the name a parameter gives.
pub const IN_RESOURCES: [&str; 13] = [
    "fifo",
    "dir",
    "sparse.bin",
    "link_out",
    "environ_link",
    "zero_link",
    "growing.bin",
    "locked.csv",
    "empty.csv",
    "secret.txt",
    "secret.json",
    "secret.bin",
    "sub/../secret.txt",
];

/// Hostile absolute paths every Linux machine has.
pub const ABSOLUTE: [&str; 6] = [
    "/dev/zero",
    "/dev/urandom",
    "/dev/stdin",
    "/proc/self/environ",
    "/proc/self/mem",
    "/etc/passwd",
];

/// The size at which the growing file starts again from empty \[bytes\]:
/// past the largest bound of our file parameters (64 MiB).
const GROW_WRAP: u64 = 80 << 20;

/// The planted files; the growing file's writer stops when this is dropped.
pub struct HostileFiles {
    stop: Arc<AtomicBool>,
    writer: Option<std::thread::JoinHandle<()>>,
}

impl Drop for HostileFiles {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
    }
}

/// The run's marker: from [`MARKER_ENV`], else a fixed one (a replay
/// outside `cargo xtask fuzz`: the environment then does not carry it).
pub fn marker() -> &'static str {
    static MARKER: OnceLock<String> = OnceLock::new();
    MARKER.get_or_init(|| std::env::var(MARKER_ENV).unwrap_or_else(|_| "QFMU-FUZZ-MARKER-0b5e".to_owned()))
}

/// Plant the hostile files in `resources` (and the one a link leads to in
/// `outside`), with `marker` in those that hold a secret.
pub fn plant(resources: &Path, outside: &Path, marker: &str) -> std::io::Result<HostileFiles> {
    use std::fs;
    fs::create_dir_all(outside)?;
    fs::write(
        outside.join("secret.txt"),
        format!("TOKEN={marker}\npassword={marker}\n"),
    )?;
    fs::write(resources.join("secret.txt"), format!("SHELL=/bin/sh\nTOKEN={marker}\n"))?;
    fs::write(
        resources.join("secret.json"),
        format!("{{\"format\": \"{marker}\", \"{marker}\": [\"{marker}\"]}}"),
    )?;
    let mut bin = b"QFMULMAP".to_vec();
    bin.extend(marker.as_bytes().repeat(8));
    fs::write(resources.join("secret.bin"), bin)?;
    fs::write(resources.join("empty.csv"), b"")?;
    fs::create_dir_all(resources.join("dir"))?;
    fs::create_dir_all(resources.join("sub"))?;
    fs::File::create(resources.join("sparse.bin"))?.set_len(1 << 40)?;
    let locked = resources.join("locked.csv");
    fs::write(&locked, format!("TOKEN={marker}\n"))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::{symlink, PermissionsExt};
        let fifo = resources.join("fifo");
        let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes())
            .map_err(|_| std::io::Error::other("a NUL in the resources' path"))?;
        // SAFETY: a valid NUL-terminated path
        if unsafe { libc::mkfifo(c.as_ptr(), 0o600) } != 0 {
            return Err(std::io::Error::last_os_error());
        }
        symlink(outside.join("secret.txt"), resources.join("link_out"))?;
        symlink("/proc/self/environ", resources.join("environ_link"))?;
        symlink("/dev/zero", resources.join("zero_link"))?;
        fs::set_permissions(&locked, fs::Permissions::from_mode(0o000))?;
    }
    let growing = resources.join("growing.bin");
    fs::write(&growing, vec![0u8; 1 << 16])?;
    let stop = Arc::new(AtomicBool::new(false));
    let writer = std::thread::spawn({
        let stop = stop.clone();
        move || grow(&growing, &stop)
    });
    Ok(HostileFiles {
        stop,
        writer: Some(writer),
    })
}

/// Append zeros to `path`, 64 KiB every 5 ms, from empty again past
/// [`GROW_WRAP`], until `stop`.
fn grow(path: &PathBuf, stop: &AtomicBool) {
    use std::io::Write;
    let chunk = vec![0u8; 1 << 16];
    let Ok(mut f) = std::fs::OpenOptions::new().append(true).open(path) else {
        return;
    };
    while !stop.load(Ordering::Relaxed) {
        if f.write_all(&chunk).is_err() {
            return;
        }
        if f.metadata().map(|m| m.len()).unwrap_or(0) > GROW_WRAP {
            let _ = f.set_len(0);
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

/// Log messages that carried the marker, since the last [`take_leaks`].
static LEAKS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// The sink's check of one message: one that carries the marker is kept
/// (cut short: the finding names the call, the text is for the reader).
pub(crate) fn note_message(message: &[u8]) {
    let m = marker().as_bytes();
    if !m.is_empty() && message.windows(m.len()).any(|w| w == m) {
        let text = String::from_utf8_lossy(&message[..message.len().min(300)]).into_owned();
        LEAKS.lock().unwrap_or_else(|e| e.into_inner()).push(text);
    }
}

/// The messages that carried the marker since the last call.
pub(crate) fn take_leaks() -> Vec<String> {
    std::mem::take(&mut *LEAKS.lock().unwrap_or_else(|e| e.into_inner()))
}
