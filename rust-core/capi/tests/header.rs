//! The checked-in C header must be exactly what cbindgen (pinned in Cargo.toml) generates from
//! the sources. Refresh it with
//!   FIBERFOAM_UPDATE_HEADER=1 cargo test -p fiberfoam-capi --test header

use std::path::Path;

const REFRESH: &str = "FIBERFOAM_UPDATE_HEADER=1 cargo test -p fiberfoam-capi --test header";

fn generate() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/lib.rs"))
        .generate()
        .expect("cbindgen failed on src/");
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).expect("cbindgen wrote UTF-8")
}

#[test]
fn checked_in_header_is_up_to_date() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/fiberfoam.h");
    let generated = generate();
    if std::env::var_os("FIBERFOAM_UPDATE_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("writing include/fiberfoam.h");
        return;
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "cannot read {}: {e}; generate it with `{REFRESH}`",
            path.display()
        )
    });
    if checked_in != generated {
        let line = checked_in
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "the files differ in length".to_string(),
                |i| format!("first difference at line {}", i + 1),
            );
        panic!(
            "include/fiberfoam.h is out of date with src/ ({line}); refresh it with `{REFRESH}`"
        );
    }
}

#[test]
fn header_declares_the_contract_names() {
    let h = generate();
    for name in [
        "FIBERFOAM_OK = 0",
        "FIBERFOAM_INVALID_UTF8 = 9",
        "FIBERFOAM_OUT_OF_MEMORY = 10",
        "FIBERFOAM_INERTIAL_DRAG_OFF 0",
        "FIBERFOAM_INERTIAL_DRAG_ON 1",
        "FIBERFOAM_INERTIAL_DRAG_AUTO 2",
        "FIBERFOAM_CONSTRAINT_FREE 0",
        "FIBERFOAM_CONSTRAINT_CLAMPED 1",
        "FIBERFOAM_CONSTRAINT_PINNED_START 2",
        "FIBERFOAM_CONSTRAINT_PINNED_END 3",
        "typedef struct fiberfoam_cloud fiberfoam_cloud;",
        "double gravity_vector[3];",
        "double frame[9];",
        "size_t fiber;",
        "enum fiberfoam_status fiberfoam_cloud_step(struct fiberfoam_cloud *cloud,",
        "void fiberfoam_cloud_free(struct fiberfoam_cloud *cloud);",
        "const char *fiberfoam_version(void);",
    ] {
        assert!(h.contains(name), "the generated header lacks `{name}`");
    }
    for (part, value) in [
        ("MAJOR", env!("CARGO_PKG_VERSION_MAJOR")),
        ("MINOR", env!("CARGO_PKG_VERSION_MINOR")),
        ("PATCH", env!("CARGO_PKG_VERSION_PATCH")),
    ] {
        let line = format!("#define FIBERFOAM_VERSION_{part} {value}\n");
        assert!(
            h.contains(&line),
            "the header lacks `{}` (the version in Cargo.toml)",
            line.trim_end()
        );
    }
}
