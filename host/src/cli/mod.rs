//! The `railslip` command line: argument structure and dispatch.
//!
//! Every command prints human-readable text by default and exactly one JSON object on
//! stdout with `--json`. Errors go to stderr as one line naming what was wrong.

mod budget;
pub mod can;
mod contact;
mod contact_table;
mod converge;
mod fmu;
pub mod hil;
pub mod modes;
mod output;
mod report;
pub mod run;
mod scenarios;
mod sweep;
mod track;
mod wagon;

use clap::{Parser, Subcommand};

pub use self::contact::{
    ContactCommand, CreepArgs, CreepReport, HertzArgs, HertzReport, KalkerArgs, KalkerReport,
    creep, hertz, kalker,
};
pub use self::contact_table::TableArgs;
pub use self::output::Report;
pub use self::track::TrackCommand;
use crate::HostError;

/// railslip: wagon–track dynamics for wheel stick–slip and rail corrugation on curves.
#[derive(Debug, Parser)]
#[command(name = "railslip", version, about, long_about = None)]
pub struct Cli {
    /// Print one JSON object on stdout instead of human-readable text.
    #[arg(long, global = true)]
    pub json: bool,
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The top-level commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Wheel–rail contact mechanics: Hertz, Kalker, creep forces, contact-geometry tables.
    #[command(subcommand)]
    Contact(ContactCommand),
    /// The modal track: pinned-pinned frequencies, receptance, static deflection.
    #[command(subcommand)]
    Track(TrackCommand),
    /// The 78-DOF wagon: static wheel loads and linearised modes.
    #[command(subcommand)]
    Wagon(wagon::WagonCommand),
    /// The built-in scenarios, one as TOML (--show), or every settable key (--keys).
    Scenarios(scenarios::ScenariosArgs),
    /// Run a scenario over its curve: summary.json, timeseries.csv and figures.
    Run(run::RunArgs),
    /// A parametric sweep over a base scenario (parallel, shardable, resumable).
    Sweep(sweep::SweepArgs),
    /// The convergence study of a scenario over modes × time steps: every per-wheel
    /// quantity against its refinements, and the smallest converged resolution.
    Converge(converge::ConvergeArgs),
    /// The modes of the coupled wagon–track–contact model linearised about the running
    /// state at a station: frequency, damping and the DOF groups each is made of.
    Modes(modes::ModesArgs),
    /// Run every paper scenario and write the findings against the paper's (Markdown).
    Report(report::ReportArgs),
    /// Print the DBC of the CAN protocol (the file can/railslip.dbc).
    Dbc,
    /// Bus load of the contact frames at worst-case bit stuffing.
    Busload(can::BusloadArgs),
    /// Run the plant on a CAN bus: contact frames out, commands in (real time or lockstep).
    Hil(hil::HilArgs),
    /// A minimal rig peer: SYNCs to a lockstep plant, an optional friction command, and a
    /// record of the answers.
    Rig(hil::RigArgs),
    /// Decode the railslip frames of a `candump -L` log into JSON lines.
    Decode(can::DecodeArgs),
    /// The step-time distribution on this machine beside its own wake-up latency at the
    /// step period, and whether a step rate fits with a margin of two.
    Budget(budget::BudgetArgs),
    /// Build the plant as an FMI 3.0 co-simulation FMU (model description, binary,
    /// scenario).
    Fmu(fmu::FmuArgs),
}

/// Runs a parsed command line, printing its report on stdout.
///
/// # Errors
///
/// [`HostError`] naming the bad input, or the output that could not be written.
pub fn run(cli: Cli) -> Result<(), HostError> {
    match cli.command {
        Command::Contact(cmd) => contact::run(cmd, cli.json),
        Command::Track(cmd) => track::run(cmd, cli.json),
        Command::Wagon(cmd) => wagon::run(cmd, cli.json),
        Command::Scenarios(args) => scenarios::run(&args, cli.json),
        Command::Run(args) => run::run(&args, cli.json),
        Command::Sweep(args) => sweep::run(&args, cli.json),
        Command::Converge(args) => converge::run(&args, cli.json),
        Command::Modes(args) => modes::run(&args, cli.json),
        Command::Report(args) => report::run(&args, cli.json),
        Command::Dbc => can::dbc(),
        Command::Busload(args) => output::emit(&can::busload(&args)?, cli.json),
        Command::Hil(args) => hil::hil(&args, cli.json),
        Command::Rig(args) => hil::rig(&args, cli.json),
        Command::Decode(args) => can::decode(&args, cli.json),
        Command::Budget(args) => budget::run(&args, cli.json),
        Command::Fmu(args) => fmu::run(&args, cli.json),
    }
}
