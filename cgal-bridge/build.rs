//! Compiles the CGAL side (`src/*.cc`, one translation unit per file so they build in
//! parallel) and links GMP and MPFR. CGAL 5.5 is header-only (Debian `libcgal-dev`).
fn main() {
    let mut sources: Vec<std::path::PathBuf> = std::fs::read_dir("src")
        .expect("src/")
        .map(|e| e.expect("dir entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "cc"))
        .collect();
    sources.sort();
    let mut b = cxx_build::bridge("src/lib.rs");
    b.files(&sources)
        .include("src")
        .flag_if_supported("-std=c++17")
        .flag("-frounding-math")
        // CGAL's own warnings are not ours.
        .flag_if_supported("-Wno-unused-parameter")
        .flag_if_supported("-Wno-deprecated-declarations")
        .opt_level(2)
        // No debug info: `-g` on CGAL's templates nearly doubles the compile time (arrangement.cc:
        // 46 s with it, 25 s without, on the 2-core CI machine's kind).
        .debug(false);
    b.compile("penumbra_cgal");
    println!("cargo:rustc-link-lib=mpfr");
    println!("cargo:rustc-link-lib=gmp");
    for s in &sources {
        println!("cargo:rerun-if-changed={}", s.display());
    }
    println!("cargo:rerun-if-changed=src/bridge.h");
    println!("cargo:rerun-if-changed=src/lib.rs");
}
