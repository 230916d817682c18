//! `fmuResourceLocation` → a filesystem path, as real importers pass it.
//!
//! Accepted forms (RFC 8089 and what tools do in practice): `file:/path`,
//! `file:///path`, `file:////path` (OMSimulator and ecos), and
//! `file://localhost/path`. Percent-escapes are decoded as UTF-8; `+` stays a
//! literal plus (it means a space only in query strings). The result is always
//! absolute: a relative location is refused rather than resolved against the
//! working directory.

use std::path::PathBuf;

/// Why a resource location could not be turned into a directory path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum UriError {
    /// Not a `file:` URI.
    NotFileScheme(String),
    /// `file://host/...` with a host other than `localhost`.
    RemoteHost(String),
    /// A `%` not followed by two hex digits.
    BadEscape(String),
    /// The decoded bytes are not UTF-8.
    NotUtf8(String),
    /// The path part is empty or relative.
    NotAbsolute(String),
}

impl std::fmt::Display for UriError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            UriError::NotFileScheme(u) => write!(f, "'{u}' is not a file: URI"),
            UriError::RemoteHost(u) => write!(f, "'{u}' names a remote host; only local files are supported"),
            UriError::BadEscape(u) => write!(f, "'{u}' has a malformed percent-escape"),
            UriError::NotUtf8(u) => write!(f, "'{u}' does not decode to UTF-8"),
            UriError::NotAbsolute(u) => write!(f, "'{u}' does not hold an absolute path"),
        }
    }
}

/// Decode `%XX` escapes into UTF-8 text.
fn percent_decode(s: &str) -> Result<String, UriError> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| UriError::BadEscape(s.to_owned()))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| UriError::NotUtf8(s.to_owned()))
}

/// Turn a resource location URI into an absolute directory path.
pub fn resource_path(uri: &str) -> Result<PathBuf, UriError> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| UriError::NotFileScheme(uri.to_owned()))?;
    let path_part = if let Some(after) = rest.strip_prefix("//") {
        // Authority form: file://host/path, file:///path, file:////path.
        if after.starts_with('/') {
            after
        } else {
            let slash = after.find('/').unwrap_or(after.len());
            let host = &after[..slash];
            if !host.eq_ignore_ascii_case("localhost") {
                return Err(UriError::RemoteHost(uri.to_owned()));
            }
            &after[slash..]
        }
    } else {
        rest
    };
    // Collapse the leading run of slashes (file:////path) into one.
    let trimmed = path_part.trim_start_matches('/');
    if trimmed.len() == path_part.len() {
        return Err(UriError::NotAbsolute(uri.to_owned()));
    }
    let decoded = percent_decode(&format!("/{trimmed}"))?;
    Ok(PathBuf::from(decoded))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_form_real_tools_pass() {
        let expect = PathBuf::from("/tmp/fmu/resources");
        for uri in [
            "file:/tmp/fmu/resources",
            "file:///tmp/fmu/resources",
            "file:////tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "file://LOCALHOST/tmp/fmu/resources",
        ] {
            assert_eq!(resource_path(uri).unwrap(), expect, "{uri}");
        }
    }

    #[test]
    fn trailing_slash_is_kept_harmlessly() {
        assert_eq!(resource_path("file:///a/b/").unwrap(), PathBuf::from("/a/b/"));
    }

    #[test]
    fn percent_escapes_decode_as_utf8_and_plus_stays() {
        assert_eq!(
            resource_path("file:///tmp/with%20space/%C3%BCn%C3%AFcode/a+b").unwrap(),
            PathBuf::from("/tmp/with space/ünïcode/a+b")
        );
        // Unescaped non-ASCII, as some tools pass it, is taken as is.
        assert_eq!(resource_path("file:///tmp/ü x").unwrap(), PathBuf::from("/tmp/ü x"));
    }

    #[test]
    fn malformed_locations_are_refused() {
        assert!(matches!(resource_path("/tmp/x"), Err(UriError::NotFileScheme(_))));
        assert!(matches!(resource_path("http://x/y"), Err(UriError::NotFileScheme(_))));
        assert!(matches!(
            resource_path("file://server/share"),
            Err(UriError::RemoteHost(_))
        ));
        assert!(matches!(resource_path("file:///a%2"), Err(UriError::BadEscape(_))));
        assert!(matches!(resource_path("file:///a%zz"), Err(UriError::BadEscape(_))));
        assert!(matches!(resource_path("file:///a%ff"), Err(UriError::NotUtf8(_))));
        assert!(matches!(
            resource_path("file:relative/path"),
            Err(UriError::NotAbsolute(_))
        ));
    }
}
