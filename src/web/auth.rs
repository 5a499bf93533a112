//! Who may talk to the server: a request must name the bound address in its Host header (a page
//! on another site reaching us through DNS rebinding names its own host) and carry this launch's
//! token, as `Authorization: Bearer …`, as the cookie the page sets, or — for the page itself —
//! as `?token=…` in the URL printed at start.

use super::server::App;
use crate::error::{Error, Result};
use axum::extract::{Request, State};
use axum::http::{HeaderMap, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;

pub struct Guard {
    token: String,
    bound: SocketAddr,
}

impl Guard {
    pub fn new(bound: SocketAddr) -> Result<Guard> {
        let mut bytes = [0u8; 24];
        getrandom::fill(&mut bytes)
            .map_err(|e| Error::Server(format!("no random source for the token: {e}")))?;
        let token = bytes.iter().map(|b| format!("{b:02x}")).collect();
        Ok(Guard { token, bound })
    }

    pub fn token(&self) -> &str {
        &self.token
    }

    /// host:port for the printed URL; an unspecified bind (0.0.0.0) is reached via loopback.
    pub fn url_host(&self) -> String {
        let ip = match self.bound.ip() {
            IpAddr::V4(v4) if v4.is_unspecified() => IpAddr::from([127, 0, 0, 1]),
            IpAddr::V6(v6) if v6.is_unspecified() => IpAddr::from(std::net::Ipv6Addr::LOCALHOST),
            ip => ip,
        };
        SocketAddr::new(ip, self.bound.port()).to_string()
    }

    fn cookie_name(&self) -> String {
        // One cookie per port: two servers on one machine do not log each other out.
        format!("isoverify_token_{}", self.bound.port())
    }

    /// The Set-Cookie value the page gets with its first load.
    pub fn cookie(&self) -> String {
        format!(
            "{}={}; Path=/; HttpOnly; SameSite=Strict",
            self.cookie_name(),
            self.token
        )
    }

    /// The Host header names the bound address and port: the IP itself, `localhost` when bound
    /// to loopback, and any IP literal when bound to all interfaces. A DNS name never passes.
    fn host_ok(&self, host: &str) -> bool {
        let Some((name, port)) = host.rsplit_once(':') else {
            return false;
        };
        if port.parse::<u16>() != Ok(self.bound.port()) {
            return false;
        }
        let name = name.trim_start_matches('[').trim_end_matches(']');
        let bound = self.bound.ip();
        match name.parse::<IpAddr>() {
            Ok(ip) => ip == bound || bound.is_unspecified(),
            Err(_) => name.eq_ignore_ascii_case("localhost") && bound.is_loopback(),
        }
    }

    fn token_ok(&self, headers: &HeaderMap, query: Option<&str>) -> bool {
        let bearer = headers
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        let cookie_name = self.cookie_name();
        let cookies = headers
            .get_all(header::COOKIE)
            .iter()
            .filter_map(|v| v.to_str().ok())
            .flat_map(|v| v.split(';'))
            .filter_map(|c| c.trim().split_once('='))
            .filter(|(name, _)| *name == cookie_name)
            .map(|(_, value)| value);
        let in_query = query
            .into_iter()
            .flat_map(|q| q.split('&'))
            .filter_map(|pair| pair.strip_prefix("token="));
        bearer
            .into_iter()
            .chain(cookies)
            .chain(in_query)
            .any(|t| same(t.as_bytes(), self.token.as_bytes()))
    }
}

/// Equality that takes the same time wherever the first difference is.
fn same(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

pub async fn check(State(app): State<Arc<App>>, request: Request, next: Next) -> Response {
    let host = request
        .headers()
        .get(header::HOST)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    if !app.guard.host_ok(host) {
        return (
            StatusCode::MISDIRECTED_REQUEST,
            format!("Host \"{host}\" is not the address isoverify serve is bound to\n"),
        )
            .into_response();
    }
    if !app.guard.token_ok(request.headers(), request.uri().query()) {
        return (
            StatusCode::UNAUTHORIZED,
            "open the URL (with ?token=…) that `isoverify serve` printed\n",
        )
            .into_response();
    }
    next.run(request).await
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn host_must_name_the_bound_address() {
        let loopback = Guard::new("127.0.0.1:8123".parse().unwrap()).unwrap();
        assert!(loopback.host_ok("127.0.0.1:8123"));
        assert!(loopback.host_ok("localhost:8123"));
        assert!(!loopback.host_ok("127.0.0.1:8124"));
        assert!(!loopback.host_ok("attacker.example:8123"));
        assert!(!loopback.host_ok("127.0.0.1"));
        let all = Guard::new("0.0.0.0:8123".parse().unwrap()).unwrap();
        assert!(all.host_ok("192.168.1.7:8123"));
        assert!(!all.host_ok("localhost:8123"));
        let v6 = Guard::new("[::1]:8123".parse().unwrap()).unwrap();
        assert!(v6.host_ok("[::1]:8123"));
        assert!(v6.url_host() == "[::1]:8123");
    }
}
