//! The layers of `docs/architecture.md`, enforced: every `crate::…` path in `src/` points to the
//! importing module's own layer or one below it. The order is read from the document's table, so
//! the document and the rule cannot drift apart; a top-level module missing from the table fails
//! too. There is no allow-list.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The layer table of `docs/architecture.md`: rows `| N | `module` | … |`, bottom layer first.
fn layers() -> BTreeMap<String, usize> {
    let text =
        fs::read_to_string(root().join("docs/architecture.md")).unwrap_or_else(|e| panic!("docs/architecture.md: {e}"));
    let mut layers = BTreeMap::new();
    for line in text.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 {
            continue;
        }
        if let (Ok(rank), Some(module)) =
            (cells[1].parse::<usize>(), cells[2].strip_prefix('`').and_then(|m| m.strip_suffix('`')))
        {
            layers.insert(module.to_string(), rank);
        }
    }
    assert!(!layers.is_empty(), "docs/architecture.md has no layer table");
    layers
}

/// Every `.rs` file below `dir`, sorted.
fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// The text without comments (line comments, doc comments, block comments) and string literals,
/// line structure kept, so that only code is scanned.
fn code_only(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let bytes: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let next = bytes.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < bytes.len() && bytes[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i + 1 < bytes.len() && !(bytes[i] == '*' && bytes[i + 1] == '/') {
                if bytes[i] == '\n' {
                    out.push('\n');
                }
                i += 1;
            }
            i += 2;
        } else if c == '"' {
            i += 1;
            while i < bytes.len() && bytes[i] != '"' {
                if bytes[i] == '\\' {
                    i += 1;
                }
                if bytes.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            i += 1;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The top-level modules a code text names after `crate::`, with the line of each mention:
/// `crate::net::…`, and every first segment of a group `crate::{net::…, hw}`.
fn crate_paths(code: &str) -> Vec<(String, usize)> {
    let mut found = Vec::new();
    let mut rest = code;
    let mut offset = 0;
    while let Some(at) = rest.find("crate::") {
        let start = offset + at + "crate::".len();
        let preceded_by_ident =
            code[..offset + at].chars().next_back().is_some_and(|c| c.is_alphanumeric() || c == '_');
        let line = code[..start].matches('\n').count() + 1;
        let tail = &code[start..];
        if !preceded_by_ident {
            if let Some(group) = tail.strip_prefix('{') {
                let mut depth = 1;
                let mut item_start = true;
                let mut ident = String::new();
                for c in group.chars() {
                    match c {
                        '{' => depth += 1,
                        '}' => depth -= 1,
                        ',' if depth == 1 => item_start = true,
                        _ => {}
                    }
                    if depth == 0 {
                        break;
                    }
                    if item_start && (c.is_alphanumeric() || c == '_') {
                        ident.push(c);
                    } else if item_start && !ident.is_empty() {
                        found.push((std::mem::take(&mut ident), line));
                        item_start = c == ',';
                    }
                }
                if !ident.is_empty() {
                    found.push((ident, line));
                }
            } else {
                let ident: String = tail.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if !ident.is_empty() {
                    found.push((ident, line));
                }
            }
        }
        offset = start;
        rest = &code[start..];
    }
    found
}

/// The top-level module of a file below `src`.
fn top_module(src: &Path, file: &Path) -> Option<String> {
    let relative = file.strip_prefix(src).ok()?;
    relative.components().next().map(|c| c.as_os_str().to_string_lossy().trim_end_matches(".rs").to_string())
}

/// `#[macro_export]` macros (reachable as `crate::name!`) by the top-level module defining them.
fn exported_macros(src: &Path) -> BTreeMap<String, String> {
    let mut macros = BTreeMap::new();
    for file in sources(src) {
        let text = fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let code = code_only(&text);
        let mut exported = false;
        for line in code.lines().map(str::trim) {
            if line.starts_with("#[macro_export]") {
                exported = true;
            } else if let Some(rest) = line.strip_prefix("macro_rules!") {
                let name: String = rest.trim().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if let (true, Some(top)) = (exported, top_module(src, &file)) {
                    macros.insert(name, top);
                }
                exported = false;
            } else if !line.starts_with("#[") && !line.is_empty() {
                exported = false;
            }
        }
    }
    macros
}

/// Every upward (or unknown) edge of the tree, as `file:line: message`.
fn violations(src: &Path, layers: &BTreeMap<String, usize>) -> Vec<String> {
    let mut refused = Vec::new();
    let macros = exported_macros(src);
    for file in sources(src) {
        let relative = file.strip_prefix(src).unwrap_or(&file).to_path_buf();
        let Some(top) =
            relative.components().next().map(|c| c.as_os_str().to_string_lossy().trim_end_matches(".rs").to_string())
        else {
            continue;
        };
        // The crate root and the programs' entry points (`main.rs`, `bin/`) sit above the layers.
        if top == "lib" || top == "main" || top == "bin" {
            continue;
        }
        let Some(&own) = layers.get(&top) else {
            refused.push(format!(
                "src/{}: module `{top}` is not in the layer table of docs/architecture.md",
                relative.display()
            ));
            continue;
        };
        let text = fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        for (name, line) in crate_paths(&code_only(&text)) {
            // `crate::some_macro!` lives at the crate root but belongs to the module defining it.
            let module = macros.get(&name).cloned().unwrap_or(name);
            if module == top || module == "self" || module == "super" {
                continue;
            }
            match layers.get(&module) {
                Some(&target) if target > own => refused.push(format!(
                    "src/{}:{line}: `{top}` (layer {own}) uses `{module}` (layer {target}), a layer above it",
                    relative.display()
                )),
                Some(&target) if target == own => refused.push(format!(
                    "src/{}:{line}: `{top}` uses `{module}` of the same layer {own}",
                    relative.display()
                )),
                Some(_) => {}
                None if module.chars().next().is_some_and(char::is_uppercase) => {}
                None => refused.push(format!(
                    "src/{}:{line}: `{top}` uses `{module}`, which the layer table does not list",
                    relative.display()
                )),
            }
        }
    }
    refused
}

#[test]
fn every_import_points_down_the_layers() {
    let refused = violations(&root().join("src"), &layers());
    assert!(refused.is_empty(), "{} edges against docs/architecture.md:\n{}", refused.len(), refused.join("\n"));
}

/// No oracle: the modules that make up a robot — everything below `sim` by the layer rule, and
/// above it the planning stack, the assembly and the robot process — never name the simulator's
/// ground truth of a body (its posture, the world's robots). What a robot knows of its body it
/// reads from its own sensor devices through its engine; the simulator reaches it only through
/// `sim::attachment::RobotAttachment` (and the emulated bus).
#[test]
fn no_robot_side_module_reaches_the_simulators_ground_truth() {
    let src = root().join("src");
    let mut files = Vec::new();
    for dir in ["actors", "assembly"] {
        files.extend(sources(&src.join(dir)));
    }
    files.extend(
        sources(&src.join("process_per_robot"))
            .into_iter()
            .filter(|f| f.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("robot"))),
    );
    assert!(files.len() > 20, "the robot side's files: {files:?}");
    let mut reached = Vec::new();
    for file in &files {
        let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let code = code_only(&text);
        for (module, line) in crate_paths(&code) {
            let path_line = code.lines().nth(line.saturating_sub(1)).unwrap_or("");
            let allowed = path_line.contains("sim::attachment");
            if module == "sim" && !allowed {
                reached.push(format!("{}:{line}: {}", file.display(), path_line.trim()));
            }
        }
        for word in ["Posture", "SimBody", "ground_truth", ".posture"] {
            if let Some(line) = code.lines().position(|l| l.contains(word)) {
                reached.push(format!("{}:{}: names `{word}`", file.display(), line + 1));
            }
        }
    }
    assert!(reached.is_empty(), "robot-side code reaching the simulator's truth:\n{}", reached.join("\n"));
    // And the simulator hands a robot no body state of its own making: the body sensors it
    // delivers are built from what the robot's engine sensed, never from the posture, and the
    // world link carries no body readings at all.
    let mut oracles = Vec::new();
    for file in sources(&src.join("sim")).into_iter().chain(sources(&src.join("process_per_robot"))) {
        let code = code_only(&fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display())));
        let mut rest = code.as_str();
        while let Some(start) = rest.find("BodySensors {") {
            let built = &rest[start..];
            let end = built.find('}').unwrap_or(built.len());
            let fields = &built[..end];
            for truth in ["down()", "standing()", "posture", "inputs", "load()"] {
                if fields.contains(truth) {
                    oracles.push(format!("{}: BodySensors built from `{truth}`", file.display()));
                }
            }
            rest = &built[end..];
        }
        if file.ends_with("link/message.rs") && (code.contains("BodySensors") || code.contains("BodyInputs")) {
            oracles.push(format!("{}: the world link carries body readings", file.display()));
        }
    }
    assert!(oracles.is_empty(), "{}", oracles.join("\n"));
}

#[test]
fn every_top_level_module_is_in_the_layer_table() {
    let layers = layers();
    let lib = fs::read_to_string(root().join("src/lib.rs")).unwrap_or_else(|e| panic!("src/lib.rs: {e}"));
    let declared: Vec<&str> =
        lib.lines().filter_map(|l| l.trim().strip_prefix("pub mod ").and_then(|m| m.strip_suffix(';'))).collect();
    assert!(!declared.is_empty());
    let missing: Vec<&&str> = declared.iter().filter(|m| !layers.contains_key(**m)).collect();
    assert!(missing.is_empty(), "modules of src/lib.rs missing from docs/architecture.md: {missing:?}");
    let stale: Vec<&String> = layers.keys().filter(|m| !declared.contains(&m.as_str())).collect();
    assert!(stale.is_empty(), "docs/architecture.md lists modules src/lib.rs does not declare: {stale:?}");
}

/// The scanner itself: it must see single paths, groups, nested groups and inline paths, and
/// ignore comments and strings — otherwise the rule above could pass on a tree that breaks it.
#[test]
fn the_scanner_sees_every_form_of_path() {
    let code = code_only(
        "use crate::net::packet;\nuse crate::{hw::bus, world::{Pose, Percepts}, clock};\n\
         fn f() { crate::sim::run(); }\n// crate::cli::x\nlet s = \"crate::bench\";\n/* crate::report */",
    );
    let names: Vec<(String, usize)> = crate_paths(&code);
    let modules: Vec<&str> = names.iter().map(|(m, _)| m.as_str()).collect();
    assert_eq!(modules, ["net", "hw", "world", "clock", "sim"]);
    assert_eq!(names[4].1, 3, "the line of an inline path");
}

/// On a small tree with one upward and one sideways edge, both are refused with file and line;
/// downward edges pass.
#[test]
fn an_upward_edge_is_refused_with_file_and_line() {
    let src = Path::new(env!("CARGO_TARGET_TMPDIR")).join("architecture_upward");
    let _ = fs::remove_dir_all(&src);
    for (file, text) in [
        ("low/mod.rs", "pub mod part;\n"),
        ("low/part.rs", "use crate::clock::Clock;\n\nfn f() { crate::high::go(); }\n"),
        ("high.rs", "use crate::{low::part, clock};\n"),
        ("clock.rs", "use crate::peer::X;\n"),
        ("peer.rs", ""),
    ] {
        let path = src.join(file);
        fs::create_dir_all(path.parent().unwrap_or(&src)).unwrap_or_else(|e| panic!("{e}"));
        fs::write(&path, text).unwrap_or_else(|e| panic!("{e}"));
    }
    let layers: BTreeMap<String, usize> =
        [("clock", 1), ("peer", 1), ("low", 2), ("high", 3)].into_iter().map(|(m, r)| (m.to_string(), r)).collect();
    let refused = violations(&src, &layers);
    assert_eq!(refused.len(), 2, "{refused:?}");
    assert!(refused[0].starts_with("src/clock.rs:1: `clock` uses `peer` of the same layer 1"), "{refused:?}");
    assert!(refused[1].starts_with("src/low/part.rs:3: `low` (layer 2) uses `high` (layer 3)"), "{refused:?}");
}
