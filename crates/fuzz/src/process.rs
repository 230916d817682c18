//! What Linux tells of a process (`/proc`): resident size, its high-water
//! mark, CPU time. Where there is no `/proc` these answer None (the memory
//! oracle then stays silent, the hang oracle uses the wall clock).

use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;

/// A `kB` field of a `/proc/<pid>/status` text \[KiB\].
fn status_field(status: &str, key: &str) -> Option<u64> {
    status
        .lines()
        .find_map(|l| l.strip_prefix(key))
        .and_then(|r| r.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
}

/// This process's resident size and its high-water mark \[KiB\]
/// (`/proc/self/status`), None where there is none.
pub fn own_resident_kib() -> Option<(u64, u64)> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    Some((status_field(&status, "VmRSS:")?, status_field(&status, "VmHWM:")?))
}

/// Reset this process's resident-size high-water mark to its resident size
/// (Linux: `5` into `/proc/self/clear_refs`); false where that is not
/// possible.
pub fn reset_high_water_mark() -> bool {
    std::fs::write("/proc/self/clear_refs", b"5").is_ok()
}

/// The resident size of process `pid` \[KiB\] (`/proc/<pid>/status`).
pub fn resident_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status_field(&status, "VmRSS:")
}

/// CPU time (user + system, all threads) of process `pid` so far, from
/// `/proc/<pid>/stat` (fields 14 and 15, in clock ticks of `getconf
/// CLK_TCK`); None where there is no such file.
pub fn cpu_time(pid: u32) -> Option<Duration> {
    static TICKS: OnceLock<u64> = OnceLock::new();
    let ticks = *TICKS.get_or_init(|| {
        Command::new("getconf")
            .arg("CLK_TCK")
            .output()
            .ok()
            .and_then(|o| String::from_utf8_lossy(&o.stdout).trim().parse().ok())
            .filter(|&t: &u64| t > 0)
            .unwrap_or(100)
    });
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // the command name (field 2) is in parentheses and may hold spaces
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let used: u64 = f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?;
    Some(Duration::from_millis(used * 1000 / ticks))
}

/// The name of a signal that ends a child, for the finding's text.
pub fn signal_name(s: i32) -> &'static str {
    match s {
        4 => " (SIGILL)",
        6 => " (SIGABRT)",
        7 => " (SIGBUS)",
        8 => " (SIGFPE)",
        9 => " (SIGKILL)",
        11 => " (SIGSEGV)",
        _ => "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_process_is_measured() {
        let (rss, hwm) = own_resident_kib().expect("Linux has /proc/self/status");
        assert!(rss > 0 && hwm >= rss, "{rss} {hwm}");
        let me = std::process::id();
        assert!(resident_kib(me).is_some_and(|k| k > 0));
        // burn a little CPU: the count moves forward, never back
        let t0 = cpu_time(me).expect("/proc/self/stat");
        let mut x = 0u64;
        for i in 0..20_000_000u64 {
            x = x.wrapping_add(i * i);
        }
        std::hint::black_box(x);
        assert!(cpu_time(me).expect("again") >= t0);
    }
}
