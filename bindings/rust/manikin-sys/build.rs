//! Finds libmanikin: MANIKIN_LIB_DIR (a folder holding libmanikin.so) when set, else
//! `pkg-config --libs manikin` (the manikin.pc that `cmake --install` writes).
use std::env;
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=MANIKIN_LIB_DIR");
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
    if let Ok(dir) = env::var("MANIKIN_LIB_DIR") {
        println!("cargo:rustc-link-search=native={}", dir);
        println!("cargo:rustc-link-lib=dylib=manikin");
        return;
    }
    let output = Command::new("pkg-config").args(["--libs", "manikin"]).output();
    let libs = match output {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).into_owned(),
        _ => panic!(
            "manikin-sys: libmanikin not found. Set MANIKIN_LIB_DIR to the folder holding \
             libmanikin.so, or install manikin (cmake --install) so that `pkg-config --libs manikin` works"
        ),
    };
    for flag in libs.split_whitespace() {
        if let Some(dir) = flag.strip_prefix("-L") {
            println!("cargo:rustc-link-search=native={}", dir);
        } else if let Some(lib) = flag.strip_prefix("-l") {
            println!("cargo:rustc-link-lib=dylib={}", lib);
        }
    }
}
