//! A one-line progress bar on stderr, drawn only when stderr is a terminal.

use std::io::Write;
use std::time::{Duration, Instant};

/// Whether stderr is a terminal.
pub fn stderr_is_terminal() -> bool {
    // SAFETY: isatty only inspects the descriptor; 2 is always a valid argument.
    unsafe { libc::isatty(2) == 1 }
}

pub struct Progress {
    enabled: bool,
    start: Instant,
    last: Option<Instant>,
    end: f64,
    drawn: bool,
}

const PERIOD: Duration = Duration::from_millis(100);
const WIDTH: usize = 30;

impl Progress {
    pub fn new(enabled: bool, end: f64) -> Progress {
        Progress {
            enabled,
            start: Instant::now(),
            last: None,
            end,
            drawn: false,
        }
    }

    /// Redraws for simulated time `t` if the last redraw is at least 0.1 s old.
    pub fn update(&mut self, t: f64) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if matches!(self.last, Some(l) if now - l < PERIOD) {
            return;
        }
        self.last = Some(now);
        let frac = (t / self.end).clamp(0.0, 1.0);
        let filled = (frac * WIDTH as f64).round() as usize;
        let elapsed = (now - self.start).as_secs_f64();
        let eta = if frac > 0.0 {
            format!("{:.0} s left", elapsed * (1.0 - frac) / frac)
        } else {
            String::from("-")
        };
        let line = format!(
            "\r[{}{}] {:5.1} %  t = {:.6e} / {:.6e} s  {:.1} s, {eta}  ",
            "#".repeat(filled),
            ".".repeat(WIDTH - filled),
            100.0 * frac,
            t,
            self.end,
            elapsed
        );
        let mut err = std::io::stderr().lock();
        let _ = err.write_all(line.as_bytes());
        let _ = err.flush();
        self.drawn = true;
    }

    /// Clears the bar.
    pub fn finish(&mut self) {
        if self.drawn {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r{}\r", " ".repeat(WIDTH + 80));
            let _ = err.flush();
            self.drawn = false;
        }
    }
}
