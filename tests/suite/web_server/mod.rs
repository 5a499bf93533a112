//! `isoverify serve` for the web tests: started on a free port in a directory of the test's
//! choosing, stopped when dropped, and plain HTTP/1.0 requests to it with any headers.
#![allow(dead_code)]

pub mod browser;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};

pub struct Server {
    child: Child,
    pub url: String,
    pub port: u16,
    pub token: String,
}

impl Server {
    /// Starts `isoverify serve --port 0` in `dir` and reads the URL from its first stdout line.
    pub fn start(dir: &Path) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_isoverify"))
            .args(["serve", "--port", "0"])
            .current_dir(dir)
            .stdout(Stdio::piped())
            .spawn()
            .expect("start isoverify serve");
        let mut first = String::new();
        BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut first)
            .expect("first stdout line");
        let url = first.trim().to_string();
        let rest = url
            .strip_prefix("http://127.0.0.1:")
            .unwrap_or_else(|| panic!("the first line is the URL: {url:?}"));
        let (port, token) = rest.split_once("/?token=").expect("URL with ?token=");
        Server {
            port: port.parse().expect("port"),
            token: token.to_string(),
            url,
            child,
        }
    }

    pub fn host(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Sends one request; returns the status code, the headers and the body.
    pub fn request(
        &self,
        method: &str,
        path: &str,
        headers: &[(&str, &str)],
        body: &[u8],
    ) -> (u16, String, Vec<u8>) {
        let mut stream = TcpStream::connect(("127.0.0.1", self.port)).expect("connect");
        let mut head = format!(
            "{method} {path} HTTP/1.0\r\nContent-Length: {}\r\n",
            body.len()
        );
        for (k, v) in headers {
            head.push_str(&format!("{k}: {v}\r\n"));
        }
        head.push_str("\r\n");
        stream.write_all(head.as_bytes()).expect("send head");
        // The server may answer (413) and close before reading all of a body it refuses.
        let _ = stream.write_all(body);
        let mut response = Vec::new();
        let _ = stream.read_to_end(&mut response);
        let split = response
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .expect("a response head");
        let head = String::from_utf8_lossy(&response[..split]).into_owned();
        let status = head
            .split_whitespace()
            .nth(1)
            .and_then(|s| s.parse().ok())
            .expect("status code");
        (status, head, response[split + 4..].to_vec())
    }

    /// POST with the right Host and the token as a Bearer header.
    pub fn post(&self, path: &str, body: &[u8]) -> (u16, Vec<u8>) {
        let auth = format!("Bearer {}", self.token);
        let host = self.host();
        let (status, _, body) = self.request(
            "POST",
            path,
            &[("Host", &host), ("Authorization", &auth)],
            body,
        );
        (status, body)
    }
}

impl Server {
    /// POST expecting 200 and a JSON answer.
    pub fn post_json(&self, path: &str, body: &[u8]) -> serde_json::Value {
        let (status, answer) = self.post(path, body);
        assert_eq!(status, 200, "{path}: {}", String::from_utf8_lossy(&answer));
        serde_json::from_slice(&answer).expect("JSON")
    }

    /// GET with the right Host and the token.
    pub fn get(&self, path: &str) -> (u16, Vec<u8>) {
        let auth = format!("Bearer {}", self.token);
        let (status, _, body) = self.request(
            "GET",
            path,
            &[("Host", &self.host()), ("Authorization", &auth)],
            b"",
        );
        (status, body)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
