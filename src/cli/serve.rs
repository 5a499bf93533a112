//! `isoverify serve [--port N] [--bind ADDR] [--open]`: the GUI as a local web application. The
//! first line on stdout is the URL to open, with this launch's token.

use super::Outcome;
use crate::error::{Error, Result};
use crate::web;
use std::net::IpAddr;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Port to listen on (0: any free port)
    #[arg(long, default_value_t = 0)]
    pub port: u16,
    /// Address to bind; anything but loopback exposes the GUI to the network (token still needed)
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Open the page in the default browser
    #[arg(long)]
    pub open: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let root = std::env::current_dir().map_err(|e| Error::io(".", e))?;
    web::serve(web::Options {
        bind: args.bind,
        port: args.port,
        open: args.open,
        root,
    })?;
    Ok(Outcome::default())
}
