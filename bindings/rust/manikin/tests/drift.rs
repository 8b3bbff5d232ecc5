//! No drift between manikin-sys and the C library: every function the public headers declare
//! or libmanikin.so exports is declared in manikin-sys (and resolves when linked), and every
//! struct's size and field offsets and every constant's value equal the C compiler's.
//! MANIKIN_C_LAYOUT names the output of bindings/drift/c-layout.sh (CTest sets it).
use std::collections::{BTreeMap, BTreeSet};

use manikin::sys;

fn c_layout() -> Vec<Vec<String>> {
    let path = std::env::var("MANIKIN_C_LAYOUT").expect("MANIKIN_C_LAYOUT must name the C layout file");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {}", path, e));
    text.lines().map(|l| l.split_whitespace().map(String::from).collect()).collect()
}

#[test]
fn every_c_function_is_declared() {
    let declared: BTreeSet<&str> = sys::function_addresses().iter().map(|(name, _)| *name).collect();
    let layout = c_layout();
    let wanted: BTreeSet<&str> =
        layout.iter().filter(|l| l[0] == "function" || l[0] == "export").map(|l| l[1].as_str()).collect();
    assert!(wanted.len() > 100, "the C layout lists only {} functions", wanted.len());
    let missing: Vec<_> = wanted.difference(&declared).collect();
    assert!(missing.is_empty(), "C functions missing from manikin-sys (add them to c_functions!): {:?}", missing);
    let extra: Vec<_> = declared.difference(&wanted).collect();
    assert!(extra.is_empty(), "manikin-sys declares functions the C API does not have: {:?}", extra);
    for (name, address) in sys::function_addresses() {
        assert_ne!(address, 0, "{} did not resolve", name);
    }
}

#[test]
fn struct_layouts_match_the_c_compiler() {
    let mut c_sizes = BTreeMap::new();
    let mut c_fields: BTreeMap<String, Vec<(String, usize)>> = BTreeMap::new();
    for l in c_layout() {
        match l[0].as_str() {
            "struct" => {
                c_sizes.insert(l[1].clone(), l[2].parse::<usize>().unwrap());
            }
            "field" => c_fields.entry(l[1].clone()).or_default().push((l[2].clone(), l[3].parse().unwrap())),
            _ => {}
        }
    }
    let rust: BTreeMap<String, (usize, Vec<(String, usize)>)> = sys::struct_layouts()
        .into_iter()
        .map(|(name, size, fields)| {
            let fields = fields.into_iter().map(|(f, o)| (f.trim_start_matches("r#").to_string(), o)).collect();
            (name.to_string(), (size, fields))
        })
        .collect();
    for (name, size) in &c_sizes {
        let (rust_size, rust_fields) =
            rust.get(name).unwrap_or_else(|| panic!("struct {} is missing from manikin-sys (add it to c_structs!)", name));
        assert_eq!(rust_size, size, "size of {}", name);
        assert_eq!(rust_fields, &c_fields[name], "fields and offsets of {}", name);
    }
    let extra: Vec<_> = rust.keys().filter(|k| !c_sizes.contains_key(*k)).collect();
    assert!(extra.is_empty(), "manikin-sys declares structs the C API does not have: {:?}", extra);
}

#[test]
fn constants_match_the_c_compiler() {
    let rust: BTreeMap<&str, i64> = sys::CONSTANTS.iter().cloned().collect();
    let mut count = 0;
    for l in c_layout().iter().filter(|l| l[0] == "constant") {
        let value: i64 = l[2].parse().unwrap();
        let name = l[1].as_str();
        assert_eq!(rust.get(name), Some(&value), "constant {} (add it to c_constants!)", name);
        count += 1;
    }
    assert_eq!(count, rust.len(), "manikin-sys declares constants the C API does not have");
}
