//! Compiles the CGAL side (`src/*.cc`, one translation unit per file so they build in
//! parallel) and links GMP and MPFR. CGAL 5.5 is header-only (Debian `libcgal-dev`).
fn main() {
    // A lint run (`cargo clippy` wraps the workspace's rustc in clippy-driver) links nothing:
    // it needs the cxx-generated Rust side only, not the C++ objects. Skipping them saves the
    // CGAL compile (about a minute on two cores) in every lint run; a build reruns this script
    // (its fingerprint differs without the wrapper) and compiles them.
    if std::env::var("RUSTC_WORKSPACE_WRAPPER").is_ok_and(|w| w.contains("clippy-driver")) {
        println!("cargo:rerun-if-env-changed=RUSTC_WORKSPACE_WRAPPER");
        return;
    }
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
    // every header (bridge.h, exact.h, arr_out.h): a change must rebuild the C++
    for e in std::fs::read_dir("src").expect("src/") {
        let p = e.expect("dir entry").path();
        if p.extension().is_some_and(|e| e == "h") {
            println!("cargo:rerun-if-changed={}", p.display());
        }
    }
    println!("cargo:rerun-if-changed=src/lib.rs");
}
