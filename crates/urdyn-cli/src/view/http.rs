//! The viewer's HTTP/1.1: one request per connection, read with hard limits (httparse parses
//! the head; nothing here grows with what a client sends), GET and HEAD only, no bodies.
//! The whole head must arrive within [`HEAD_DEADLINE`] (not per read: a client sending a byte
//! every few seconds is cut off all the same), and an error response is followed by a short
//! lingering close, so a client still sending (an oversized head) reads its 431 instead of a
//! connection reset.

use std::borrow::Cow;
use std::io::{Read, Write};
use std::net::{Shutdown, TcpStream};
use std::time::{Duration, Instant};

/// Largest request head (request line and headers), bytes: larger gets 431.
pub const MAX_HEAD_BYTES: usize = 16 * 1024;
/// Most headers in a request.
const MAX_HEADERS: usize = 64;
/// How long a client may take to send its whole request head.
pub const HEAD_DEADLINE: Duration = Duration::from_secs(10);
/// How long a response may take to be taken.
const WRITE_TIMEOUT: Duration = Duration::from_secs(10);
/// After an error response: how long, and how many bytes, the rest of a request is read and
/// discarded before the connection closes.
const LINGER: (Duration, usize) = (Duration::from_secs(2), 1 << 20);

/// A parsed request head.
pub struct Request {
    /// `GET` or `HEAD` (others are answered 405 before a `Request` is made).
    pub head_only: bool,
    /// The request target as sent (`/path?query`), not decoded.
    pub target: String,
    /// The `Host` header.
    pub host: Option<String>,
}

/// A response to write.
pub struct Response {
    pub status: u16,
    pub content_type: &'static str,
    /// The body: borrowed for the embedded assets (never copied per request).
    pub body: Cow<'static, [u8]>,
    /// A file sent as the body instead of `body` (streamed, never read into memory whole),
    /// with its length.
    pub file: Option<(std::fs::File, u64)>,
    /// Extra headers (`Allow`, …).
    pub headers: Vec<(&'static str, String)>,
}

impl Response {
    pub fn new(
        status: u16,
        content_type: &'static str,
        body: impl Into<Cow<'static, [u8]>>,
    ) -> Response {
        Response {
            status,
            content_type,
            body: body.into(),
            file: None,
            headers: Vec::new(),
        }
    }

    /// A file's contents.
    pub fn file(content_type: &'static str, file: std::fs::File, len: u64) -> Response {
        Response {
            file: Some((file, len)),
            ..Response::new(200, content_type, &[][..])
        }
    }

    /// A plain-text error response.
    pub fn text(status: u16, message: &str) -> Response {
        Response::new(
            status,
            "text/plain; charset=utf-8",
            format!("{message}\n").into_bytes(),
        )
    }

    /// A JSON response.
    pub fn json(status: u16, value: &serde_json::Value) -> Response {
        Response::new(
            status,
            "application/json",
            serde_json::to_vec(value).unwrap_or_default(),
        )
    }
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        413 => "Content Too Large",
        414 => "URI Too Long",
        421 => "Misdirected Request",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        503 => "Service Unavailable",
        _ => "",
    }
}

/// Reads one request head from `stream`; on a malformed, oversized or unsupported request
/// the error response to send.
pub fn read_request(stream: &mut TcpStream) -> Result<Request, Response> {
    let deadline = Instant::now() + HEAD_DEADLINE;
    let _ = stream.set_write_timeout(Some(WRITE_TIMEOUT));
    let mut buf = vec![0u8; MAX_HEAD_BYTES];
    let mut filled = 0;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() || stream.set_read_timeout(Some(left)).is_err() {
            return Err(Response::text(408, "request not received in time"));
        }
        let n = match stream.read(&mut buf[filled..]) {
            Ok(0) => return Err(Response::text(400, "incomplete request")),
            Ok(n) => n,
            Err(_) => return Err(Response::text(408, "request not received in time")),
        };
        filled += n;
        let mut headers = [httparse::EMPTY_HEADER; MAX_HEADERS];
        let mut req = httparse::Request::new(&mut headers);
        match req.parse(&buf[..filled]) {
            Ok(httparse::Status::Complete(_)) => {
                let method = req.method.unwrap_or("");
                if method != "GET" && method != "HEAD" {
                    let mut r = Response::text(405, "only GET and HEAD are served");
                    r.headers.push(("Allow", "GET, HEAD".into()));
                    return Err(r);
                }
                let header = |name: &str| {
                    req.headers
                        .iter()
                        .find(|h| h.name.eq_ignore_ascii_case(name))
                        .and_then(|h| std::str::from_utf8(h.value).ok())
                        .map(str::to_string)
                };
                let has_body = header("content-length")
                    .is_some_and(|v| v.trim().parse::<u64>().map_or(true, |n| n > 0))
                    || header("transfer-encoding").is_some();
                if has_body {
                    return Err(Response::text(413, "requests with a body are refused"));
                }
                return Ok(Request {
                    head_only: method == "HEAD",
                    target: req.path.unwrap_or("/").to_string(),
                    host: header("host"),
                });
            }
            Ok(httparse::Status::Partial) if filled == buf.len() => {
                return Err(Response::text(431, "request head larger than 16 KiB"));
            }
            Ok(httparse::Status::Partial) => {}
            Err(httparse::Error::TooManyHeaders) => {
                return Err(Response::text(431, "more than 64 headers"));
            }
            Err(_) => return Err(Response::text(400, "malformed request")),
        }
    }
}

/// Writes `r` (no body for HEAD) and closes the connection; after an error status, what the
/// client still sends is read and dropped for a moment first (see [`LINGER`]).
pub fn write_response(stream: &mut TcpStream, r: Response, head_only: bool) {
    let error = r.status >= 400;
    send(stream, r, head_only);
    if error {
        linger(stream);
    }
}

/// Half-closes and drains: closing a socket with unread input makes the kernel send a reset,
/// which can destroy the response before the client reads it.
fn linger(stream: &mut TcpStream) {
    let _ = stream.shutdown(Shutdown::Write);
    let end = Instant::now() + LINGER.0;
    let mut sink = [0u8; 8192];
    let mut drained = 0;
    while drained < LINGER.1 {
        let left = end.saturating_duration_since(Instant::now());
        if left.is_zero() || stream.set_read_timeout(Some(left)).is_err() {
            break;
        }
        match stream.read(&mut sink) {
            Ok(0) | Err(_) => break,
            Ok(n) => drained += n,
        }
    }
}

fn send(stream: &mut TcpStream, r: Response, head_only: bool) {
    let len = r.file.as_ref().map_or(r.body.len() as u64, |(_, n)| *n);
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nConnection: close\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nReferrer-Policy: no-referrer\r\n\
         Content-Security-Policy: default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; font-src 'self'; connect-src 'self' blob: data:; frame-ancestors 'none'\r\n",
        r.status,
        reason(r.status),
        r.content_type,
        len
    );
    for (k, v) in &r.headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    head.push_str("\r\n");
    let _ = stream.write_all(head.as_bytes());
    if !head_only {
        match r.file {
            // At most the announced length, should the file have grown since.
            Some((f, n)) => {
                let _ = std::io::copy(&mut f.take(n), stream);
            }
            None => {
                let _ = stream.write_all(&r.body);
            }
        }
    }
    let _ = stream.flush();
}
