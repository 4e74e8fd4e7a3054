//! System descriptions of the two FMUs for other co-simulation tools,
//! generated from the same variable tables as their `modelDescription.xml`:
//!
//! * [`ssd`]: the `SystemStructure.ssd` of an SSP 1.0 archive
//!   (`AuvFormation.ssp`, written by [`write_ssp`]): both FMUs as
//!   components, every input, output and parameter as a connector (String
//!   outputs excepted), every connection component to component, and the
//!   paper's parameter set (every parameter at its start value) inline.
//! * [`osp_system_structure`]: `OspSystemStructure.xml` for the Open
//!   Simulation Platform (libcosim), the same connections and initial values.
//! * [`osp_model_description`]: the OSP-IS `<id>_OspModelDescription.xml`
//!   sidecar of one FMU: its units and variable groups (positions, attitudes,
//!   linear and angular velocities, forces, and generic groups for the rest).
//!
//! Connections follow `docs/fmu.md`: every controller input is fed by the
//! plant output of the same name, and every plant input by the controller
//! output of the same name, for all `auv[1..8]` blocks (unused blocks read 0
//! and their inputs are ignored, so one system serves every scenario).

use super::controller::AuvFormationController;
use super::plant::AuvFormationPlant;
use crate::fmi2::instance::table_of;
use crate::fmi2::table::{fmt_real, BaseType, Causality};
use crate::fmi2::{units, Fmi2Model};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::io::Write;
use std::path::Path;

/// Name of the SSP archive [`write_ssp`] writes.
pub const SSP_FILE: &str = "AuvFormation.ssp";
/// Name of the OSP system structure file.
pub const OSP_SYSTEM_FILE: &str = "OspSystemStructure.xml";

/// One variable of a component, as the system files need it.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    /// Structured FMI name, e.g. `auv[1].position.x`.
    pub name: String,
    /// Causality (parameter, input or output; locals are left out).
    pub causality: Causality,
    /// FMI base type.
    pub base_type: BaseType,
    /// Unit (Real variables only).
    pub unit: Option<&'static str>,
    /// Start value as written in `modelDescription.xml` (inputs and parameters).
    pub start: Option<String>,
    /// Value the system files give a parameter: its start value, unless
    /// [`SYSTEM_VALUES`] sets another.
    pub value: Option<String>,
}

/// Parameters the system files set to other than their start values
/// (component, parameter, value): every master these files are for (libcosim,
/// ecos, fmpy's SSP reader) steps Jacobi-style, passing the controller's
/// commands to the plant one communication step late, so the controller
/// plans for that delay (`delay_compensation`, docs/integration.md).
pub const SYSTEM_VALUES: &[(&str, &str, &str)] = &[("controller", "delay_compensation", "true")];

/// One FMU instance of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name in the system (`plant`, `controller`).
    pub name: &'static str,
    /// `modelIdentifier` of the FMU (its file is `<id>.fmu`).
    pub model_identifier: &'static str,
    /// Default communication step of the FMU (s).
    pub step_size: f64,
    /// Default stop time of the FMU (s).
    pub stop_time: f64,
    /// Parameters, inputs and outputs, in value-reference order.
    pub ports: Vec<Port>,
}

/// A connection from an output of one component to an input of another.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Index of the source component in [`System::components`].
    pub from: usize,
    /// Index of the destination component.
    pub to: usize,
    /// Variable name (the same on both sides).
    pub variable: String,
    /// Base type of both variables.
    pub base_type: BaseType,
}

/// The plant and the controller with their connections.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// System name (`AuvFormation`).
    pub name: &'static str,
    /// `[plant, controller]`.
    pub components: Vec<Component>,
    /// Every connection, plant → controller first, then controller → plant.
    pub connections: Vec<Connection>,
}

fn component<M: Fmi2Model>(name: &'static str) -> Result<Component, String> {
    let table = table_of::<M>()?;
    let ports = table
        .variables()
        .iter()
        .filter(|v| v.causality != Causality::Local)
        .map(|v| Port {
            name: v.name.to_string(),
            causality: v.causality,
            base_type: v.base_type(),
            unit: v.unit(),
            start: v.start_text(),
            value: SYSTEM_VALUES
                .iter()
                .find(|(c, n, _)| *c == name && *n == v.name)
                .map(|(_, _, x)| (*x).to_string())
                .or_else(|| v.start_text()),
        })
        .collect();
    Ok(Component {
        name,
        model_identifier: M::MODEL_IDENTIFIER,
        step_size: M::info().default_experiment.step_size,
        stop_time: M::info().default_experiment.stop_time,
        ports,
    })
}

fn connect(components: &[Component], from: usize, to: usize, out: &mut Vec<Connection>) {
    for p in &components[from].ports {
        if p.causality != Causality::Output {
            continue;
        }
        let sink = components[to]
            .ports
            .iter()
            .find(|q| q.causality == Causality::Input && q.name == p.name);
        if let Some(q) = sink {
            debug_assert_eq!(p.base_type, q.base_type);
            out.push(Connection {
                from,
                to,
                variable: p.name.clone(),
                base_type: p.base_type,
            });
        }
    }
}

/// The system of the two FMUs, from their variable tables.
///
/// # Errors
/// When a variable table is invalid, or an input of either FMU has no
/// output of the same name and type in the other.
pub fn system() -> Result<System, String> {
    let components = vec![
        component::<AuvFormationPlant>("plant")?,
        component::<AuvFormationController>("controller")?,
    ];
    let mut connections = Vec::new();
    connect(&components, 0, 1, &mut connections);
    connect(&components, 1, 0, &mut connections);
    for (i, c) in components.iter().enumerate() {
        for p in c.ports.iter().filter(|p| p.causality == Causality::Input) {
            let fed = connections
                .iter()
                .any(|k| k.to == i && k.variable == p.name && k.base_type == p.base_type);
            if !fed {
                return Err(format!(
                    "input `{}` of {} has no output of the same name and type",
                    p.name, c.model_identifier
                ));
            }
        }
    }
    Ok(System {
        name: "AuvFormation",
        components,
        connections,
    })
}

type W = Writer<Vec<u8>>;

fn io(e: std::io::Error) -> String {
    format!("cannot write XML: {e}")
}

fn start(w: &mut W, name: &str, attrs: &[(&str, String)]) -> Result<(), String> {
    let e = BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())));
    w.write_event(Event::Start(e)).map_err(io)
}

fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) -> Result<(), String> {
    let e = BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())));
    w.write_event(Event::Empty(e)).map_err(io)
}

fn end(w: &mut W, name: &str) -> Result<(), String> {
    w.write_event(Event::End(BytesEnd::new(name))).map_err(io)
}

fn text(w: &mut W, name: &str, value: &str) -> Result<(), String> {
    start(w, name, &[])?;
    w.write_event(Event::Text(quick_xml::events::BytesText::new(value)))
        .map_err(io)?;
    end(w, name)
}

fn writer() -> Result<W, String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .map_err(io)?;
    Ok(w)
}

fn finish(w: W) -> Result<String, String> {
    let mut s = String::from_utf8(w.into_inner()).map_err(|e| e.to_string())?;
    s.push('\n');
    Ok(s)
}

fn type_name(t: BaseType) -> &'static str {
    match t {
        BaseType::Real => "Real",
        BaseType::Integer => "Integer",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    }
}

/// Units used by `components`, sorted, without duplicates.
fn unit_names(components: &[&Component]) -> Vec<&'static str> {
    let mut u: Vec<&'static str> = components
        .iter()
        .flat_map(|c| c.ports.iter().filter_map(|p| p.unit))
        .collect();
    u.sort_unstable();
    u.dedup();
    u
}

/// `<Unit name=…><BaseUnit …/></Unit>` under element names `unit`/`base`.
fn write_units(
    w: &mut W,
    names: &[&'static str],
    unit: &str,
    base: &str,
    all_exponents: bool,
) -> Result<(), String> {
    for &u in names {
        start(w, unit, &[("name", u.to_string())])?;
        let bu = units::lookup(u).ok_or_else(|| format!("unit `{u}` has no definition"))?;
        let mut attrs: Vec<(&str, String)> = units::BASE_NAMES
            .iter()
            .zip(bu.exponents)
            .filter(|(_, e)| all_exponents || *e != 0)
            .map(|(n, e)| (*n, e.to_string()))
            .collect();
        if all_exponents || bu.factor != 1.0 {
            attrs.push(("factor", fmt_real(bu.factor)));
        }
        if all_exponents {
            attrs.push(("offset", "0.0".to_string()));
        }
        empty(w, base, &attrs)?;
        end(w, unit)?;
    }
    Ok(())
}

fn ssp_kind(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// Whether a port becomes an SSP connector: everything but String outputs
/// (no SSP master here reads String outputs, and fmpy's SSP reader fails on
/// them).
fn is_connector(p: &Port) -> bool {
    !(p.base_type == BaseType::String && p.causality == Causality::Output)
}

fn write_value(w: &mut W, prefix: &str, p: &Port, value: &str) -> Result<(), String> {
    let tag = format!("{prefix}{}", type_name(p.base_type));
    empty(w, &tag, &[("value", value.to_string())])
}

/// The `SystemStructure.ssd` (SSP 1.0) of the system.
///
/// # Errors
/// When a variable table is invalid or a unit has no definition.
pub fn ssd(sys: &System) -> Result<String, String> {
    let mut w = writer()?;
    start(
        &mut w,
        "ssd:SystemStructureDescription",
        &[
            (
                "xmlns:ssc",
                "http://ssp-standard.org/SSP1/SystemStructureCommon".into(),
            ),
            (
                "xmlns:ssd",
                "http://ssp-standard.org/SSP1/SystemStructureDescription".into(),
            ),
            (
                "xmlns:ssv",
                "http://ssp-standard.org/SSP1/SystemStructureParameterValues".into(),
            ),
            ("version", "1.0".into()),
            ("name", sys.name.into()),
            (
                "generationTool",
                format!("auv_formation {}", env!("CARGO_PKG_VERSION")),
            ),
        ],
    )?;
    start(&mut w, "ssd:System", &[("name", sys.name.into())])?;
    start(&mut w, "ssd:Elements", &[])?;
    for c in &sys.components {
        start(
            &mut w,
            "ssd:Component",
            &[
                ("name", c.name.into()),
                ("type", "application/x-fmu-sharedlibrary".into()),
                ("source", format!("resources/{}.fmu", c.model_identifier)),
            ],
        )?;
        start(&mut w, "ssd:Connectors", &[])?;
        for p in c.ports.iter().filter(|p| is_connector(p)) {
            start(
                &mut w,
                "ssd:Connector",
                &[
                    ("name", p.name.clone()),
                    ("kind", ssp_kind(p.causality).into()),
                ],
            )?;
            let tag = format!("ssc:{}", type_name(p.base_type));
            match p.unit {
                Some(u) => empty(&mut w, &tag, &[("unit", u.to_string())])?,
                None => empty(&mut w, &tag, &[])?,
            }
            end(&mut w, "ssd:Connector")?;
        }
        end(&mut w, "ssd:Connectors")?;
        start(&mut w, "ssd:ParameterBindings", &[])?;
        start(&mut w, "ssd:ParameterBinding", &[])?;
        start(&mut w, "ssd:ParameterValues", &[])?;
        start(
            &mut w,
            "ssv:ParameterSet",
            &[("version", "1.0".into()), ("name", "paper".into())],
        )?;
        start(&mut w, "ssv:Parameters", &[])?;
        for p in c
            .ports
            .iter()
            .filter(|p| p.causality == Causality::Parameter)
        {
            let value = p.value.clone().unwrap_or_default();
            start(&mut w, "ssv:Parameter", &[("name", p.name.clone())])?;
            match p.unit {
                Some(u) => {
                    let tag = format!("ssv:{}", type_name(p.base_type));
                    empty(&mut w, &tag, &[("value", value), ("unit", u.to_string())])?;
                }
                None => write_value(&mut w, "ssv:", p, &value)?,
            }
            end(&mut w, "ssv:Parameter")?;
        }
        end(&mut w, "ssv:Parameters")?;
        end(&mut w, "ssv:ParameterSet")?;
        end(&mut w, "ssd:ParameterValues")?;
        end(&mut w, "ssd:ParameterBinding")?;
        end(&mut w, "ssd:ParameterBindings")?;
        end(&mut w, "ssd:Component")?;
    }
    end(&mut w, "ssd:Elements")?;
    start(&mut w, "ssd:Connections", &[])?;
    for k in &sys.connections {
        empty(
            &mut w,
            "ssd:Connection",
            &[
                ("startElement", sys.components[k.from].name.into()),
                ("startConnector", k.variable.clone()),
                ("endElement", sys.components[k.to].name.into()),
                ("endConnector", k.variable.clone()),
            ],
        )?;
    }
    end(&mut w, "ssd:Connections")?;
    end(&mut w, "ssd:System")?;
    let comps: Vec<&Component> = sys.components.iter().collect();
    start(&mut w, "ssd:Units", &[])?;
    write_units(
        &mut w,
        &unit_names(&comps),
        "ssc:Unit",
        "ssc:BaseUnit",
        false,
    )?;
    end(&mut w, "ssd:Units")?;
    let stop = sys
        .components
        .iter()
        .map(|c| c.stop_time)
        .fold(0.0, f64::max);
    empty(
        &mut w,
        "ssd:DefaultExperiment",
        &[("startTime", "0.0".into()), ("stopTime", fmt_real(stop))],
    )?;
    end(&mut w, "ssd:SystemStructureDescription")?;
    finish(w)
}

/// The `OspSystemStructure.xml` (libcosim) of the system: the FMUs as
/// `<id>.fmu` beside it (with their `<id>_OspModelDescription.xml`), step
/// `step_size` (s), the paper's parameter set as initial values, every
/// connection: a `VariableGroupConnection` per vehicle for positions,
/// attitudes, velocities and commands, a `VariableConnection` for the rest.
///
/// # Errors
/// When writing fails.
pub fn osp_system_structure(sys: &System, step_size: f64) -> Result<String, String> {
    let mut w = writer()?;
    start(
        &mut w,
        "OspSystemStructure",
        &[
            (
                "xmlns",
                "http://opensimulationplatform.com/MSMI/OSPSystemStructure".into(),
            ),
            ("version", "0.1".into()),
        ],
    )?;
    text(&mut w, "StartTime", "0.0")?;
    text(&mut w, "BaseStepSize", &fmt_real(step_size))?;
    text(&mut w, "Algorithm", "fixedStep")?;
    start(&mut w, "Simulators", &[])?;
    for c in &sys.components {
        start(
            &mut w,
            "Simulator",
            &[
                ("name", c.name.into()),
                ("source", format!("{}.fmu", c.model_identifier)),
                ("stepSize", fmt_real(step_size)),
            ],
        )?;
        start(&mut w, "InitialValues", &[])?;
        for p in c
            .ports
            .iter()
            .filter(|p| p.causality == Causality::Parameter)
        {
            start(&mut w, "InitialValue", &[("variable", p.name.clone())])?;
            write_value(&mut w, "", p, p.value.as_deref().unwrap_or_default())?;
            end(&mut w, "InitialValue")?;
        }
        end(&mut w, "InitialValues")?;
        end(&mut w, "Simulator")?;
    }
    end(&mut w, "Simulators")?;
    // Connections whose variables form the same group (type, name and
    // members) on both sides become one VariableGroupConnection, so libcosim
    // reads the OSP-IS sidecars; the rest are VariableConnections.
    let groups: Vec<Vec<Group<'_>>> = sys.components.iter().map(variable_groups).collect();
    let mut grouped: Vec<(usize, usize, &str)> = Vec::new();
    let mut in_group = vec![false; sys.connections.len()];
    for (j, k) in sys.connections.iter().enumerate() {
        let find = |i: usize| {
            groups[i]
                .iter()
                .find(|g| g.2.iter().any(|p| p.name == k.variable))
        };
        if let (Some(a), Some(b)) = (find(k.from), find(k.to)) {
            let same = a.0 == b.0
                && a.1 == b.1
                && a.2.len() == b.2.len()
                && a.2.iter().zip(&b.2).all(|(p, q)| p.name == q.name);
            if same {
                in_group[j] = true;
                if !grouped.iter().any(|g| g.0 == k.from && g.2 == a.1) {
                    grouped.push((k.from, k.to, a.1.as_str()));
                }
            }
        }
    }
    start(&mut w, "Connections", &[])?;
    for (j, k) in sys.connections.iter().enumerate() {
        if in_group[j] {
            continue;
        }
        start(&mut w, "VariableConnection", &[])?;
        for i in [k.from, k.to] {
            empty(
                &mut w,
                "Variable",
                &[
                    ("simulator", sys.components[i].name.into()),
                    ("name", k.variable.clone()),
                ],
            )?;
        }
        end(&mut w, "VariableConnection")?;
    }
    for (from, to, name) in grouped {
        start(&mut w, "VariableGroupConnection", &[])?;
        for i in [from, to] {
            empty(
                &mut w,
                "VariableGroup",
                &[
                    ("simulator", sys.components[i].name.into()),
                    ("name", name.to_string()),
                ],
            )?;
        }
        end(&mut w, "VariableGroupConnection")?;
    }
    end(&mut w, "Connections")?;
    end(&mut w, "OspSystemStructure")?;
    finish(w)
}

/// OSP-IS variable-group type of a port: by the last part of its name and
/// its unit. Ports of no physical group are `None` (they go to a Generic
/// group per kind).
fn group_type(p: &Port) -> Option<&'static str> {
    let (_, leaf) = p.name.rsplit_once('.').unwrap_or(("", &p.name));
    let kind = p.name.rsplit('.').nth(1).unwrap_or("");
    match (kind, leaf, p.unit) {
        ("position", _, Some("m")) => Some("LinearDisplacement"),
        ("attitude", _, Some("rad")) => Some("AngularDisplacement"),
        ("velocity", "u" | "v" | "w", Some("m/s")) => Some("LinearVelocity"),
        ("velocity", "q" | "r", Some("rad/s")) => Some("AngularVelocity"),
        (_, _, Some("N")) => Some("Force"),
        (_, _, Some("N.m")) => Some("Torque"),
        _ => None,
    }
}

/// Group name of a port: the name without its last part, dots and brackets
/// made `_` (`auv[1].velocity.u` → `auv_1_velocity` plus the type's suffix
/// where one prefix holds two types, e.g. `auv_1_velocity_linear`).
fn group_name(p: &Port, ty: &str) -> String {
    let prefix = p.name.rsplit_once('.').map_or("", |(a, _)| a);
    let base: String = prefix
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect::<String>()
        .split('_')
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join("_");
    match ty {
        "LinearVelocity" => format!("{base}_linear"),
        "AngularVelocity" => format!("{base}_angular"),
        _ => base,
    }
}

/// One OSP-IS variable group: (type, name, member ports).
pub type Group<'a> = (&'static str, String, Vec<&'a Port>);

/// The variable groups of one component, in order of first appearance: one
/// per vehicle and quantity (positions, attitudes, linear and angular
/// velocities, thrust forces, and the commands as a Generic group).
pub fn variable_groups(c: &Component) -> Vec<Group<'_>> {
    let mut groups: Vec<Group<'_>> = Vec::new();
    for p in c
        .ports
        .iter()
        .filter(|p| p.causality != Causality::Parameter)
    {
        let (ty, name) = match group_type(p) {
            Some(ty) => (ty, group_name(p, ty)),
            None if p.name.contains(".command.") => ("Generic", group_name(p, "Generic")),
            None => continue,
        };
        match groups.iter_mut().find(|(t, n, _)| *t == ty && *n == name) {
            Some(g) => g.2.push(p),
            None => groups.push((ty, name, vec![p])),
        }
    }
    groups
}

/// The OSP-IS `OspModelDescription.xml` sidecar of one component: its units
/// and its variable groups (one group per vehicle and quantity: positions,
/// attitudes, linear and angular velocities, thrust forces; the commands
/// and everything else of a vehicle in Generic groups).
///
/// # Errors
/// When a unit has no definition.
pub fn osp_model_description(c: &Component) -> Result<String, String> {
    let mut w = writer()?;
    start(
        &mut w,
        "OspModelDescription",
        &[
            (
                "xmlns",
                "https://open-simulation-platform.com/OspModelDescription/1.0.0".into(),
            ),
            ("version", "1.0".into()),
        ],
    )?;
    start(&mut w, "UnitDefinitions", &[])?;
    write_units(&mut w, &unit_names(&[c]), "Unit", "BaseUnit", true)?;
    end(&mut w, "UnitDefinitions")?;
    let groups = variable_groups(c);
    start(&mut w, "VariableGroups", &[])?;
    for (ty, name, ports) in &groups {
        start(&mut w, ty, &[("name", name.clone())])?;
        for p in ports {
            let mut attrs = vec![("ref", p.name.clone())];
            if let Some(u) = p.unit {
                attrs.push(("unit", u.to_string()));
            }
            empty(&mut w, "Variable", &attrs)?;
        }
        end(&mut w, ty)?;
    }
    end(&mut w, "VariableGroups")?;
    end(&mut w, "OspModelDescription")?;
    finish(w)
}

/// Writes `ssp` (an SSP 1.0 archive): `SystemStructure.ssd` and the FMUs
/// (`fmus` holds `<id>.fmu` for every component) under `resources/`.
/// Entries carry a fixed date, so the same FMUs give the same archive.
///
/// # Errors
/// A missing FMU, I/O failures.
pub fn write_ssp(sys: &System, fmus: &Path, ssp: &Path) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let ssd = ssd(sys)?;
    let file = std::fs::File::create(ssp).map_err(|e| format!("{}: {e}", ssp.display()))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let zerr = |e: zip::result::ZipError| format!("{}: {e}", ssp.display());
    let ioerr = |e: std::io::Error| format!("{}: {e}", ssp.display());
    z.start_file("SystemStructure.ssd", opts).map_err(zerr)?;
    z.write_all(ssd.as_bytes()).map_err(ioerr)?;
    z.add_directory("resources/", opts.unix_permissions(0o755))
        .map_err(zerr)?;
    for c in &sys.components {
        let src = fmus.join(format!("{}.fmu", c.model_identifier));
        let bytes = std::fs::read(&src).map_err(|e| format!("{}: {e}", src.display()))?;
        z.start_file(format!("resources/{}.fmu", c.model_identifier), opts)
            .map_err(zerr)?;
        z.write_all(&bytes).map_err(ioerr)?;
    }
    z.finish().map_err(zerr)?;
    Ok(())
}

/// Writes into `dir` (which holds the packaged FMUs): [`SSP_FILE`],
/// [`OSP_SYSTEM_FILE`] (communication step `step_size`) and
/// `<id>_OspModelDescription.xml` per FMU. Returns the paths written.
///
/// # Errors
/// A missing FMU, an invalid table, I/O failures.
pub fn write_all(dir: &Path, step_size: f64) -> Result<Vec<std::path::PathBuf>, String> {
    let sys = system()?;
    let mut out = Vec::new();
    let ssp = dir.join(SSP_FILE);
    write_ssp(&sys, dir, &ssp)?;
    out.push(ssp);
    let osp = dir.join(OSP_SYSTEM_FILE);
    std::fs::write(&osp, osp_system_structure(&sys, step_size)?)
        .map_err(|e| format!("{}: {e}", osp.display()))?;
    out.push(osp);
    for c in &sys.components {
        let p = dir.join(format!("{}_OspModelDescription.xml", c.model_identifier));
        std::fs::write(&p, osp_model_description(c)?)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        out.push(p);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_input_is_fed_by_one_output_of_the_same_name() {
        let sys = system().unwrap();
        let plant_inputs = sys.components[0]
            .ports
            .iter()
            .filter(|p| p.causality == Causality::Input)
            .count();
        let ctrl_inputs = sys.components[1]
            .ports
            .iter()
            .filter(|p| p.causality == Causality::Input)
            .count();
        assert_eq!(sys.connections.len(), plant_inputs + ctrl_inputs);
        assert!(sys
            .connections
            .iter()
            .any(|k| k.from == 0 && k.variable == "mission.complete"));
        assert!(sys
            .connections
            .iter()
            .any(|k| k.from == 1 && k.variable == "auv[8].command.yaw_accel"));
    }

    #[test]
    fn ssd_names_every_connection_and_the_parameters() {
        let sys = system().unwrap();
        let x = ssd(&sys).unwrap();
        assert_eq!(x.matches("<ssd:Connection ").count(), sys.connections.len());
        assert!(x.contains(r#"<ssv:Parameter name="scenario">"#));
        assert!(x.contains(r#"<ssv:String value="paper.toml"/>"#));
        assert!(x.contains(r#"<ssc:Unit name="m/s2">"#));
        assert!(!x.contains(r#"name="auv[1].name""#));
    }

    #[test]
    fn osp_groups_cover_positions_velocities_and_forces() {
        let sys = system().unwrap();
        let plant = osp_model_description(&sys.components[0]).unwrap();
        for needle in [
            r#"<LinearDisplacement name="auv_1_position">"#,
            r#"<AngularDisplacement name="auv_1_attitude">"#,
            r#"<LinearVelocity name="auv_1_velocity_linear">"#,
            r#"<AngularVelocity name="auv_1_velocity_angular">"#,
            r#"<Force name="auv_1_thrust">"#,
            r#"<Generic name="auv_1_command">"#,
        ] {
            assert!(plant.contains(needle), "{needle}");
        }
        let osp = osp_system_structure(&sys, 0.5).unwrap();
        // per vehicle: position (3), attitude (2), linear (3) and angular (2)
        // velocity, command (5) go by group
        let n = crate::fmu::common::MAX_VEHICLES;
        assert_eq!(osp.matches("<VariableGroupConnection>").count(), 5 * n);
        assert_eq!(
            osp.matches("<VariableConnection>").count(),
            sys.connections.len() - 15 * n
        );
        assert!(osp.contains("<BaseStepSize>0.5</BaseStepSize>"));
    }
}
