//! Prints a preset's hover derivatives and eigenvalues: `cargo run -p turb-vehicles --example describe -- uh60`.
fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "uh60".into());
    let v = turb_vehicles::presets::preset(&name).expect("unknown preset").expect("builds");
    println!("{}", v.name());
    let names = v.state_names();
    for (label, m) in [("A", v.a()), ("B", v.b()), ("Bt", v.bt())] {
        for (i, name) in names.iter().enumerate() {
            let row: String = (0..m.ncols()).map(|j| format!("{:10.4}", m[(i, j)])).collect();
            println!("{label:<2} {name:>5}: {row}");
        }
    }
    for m in turb_vehicles::modes(&v).unwrap() {
        println!("{:>24}: {:.4} {:+.4}i", m.name, m.eigenvalue.re, m.eigenvalue.im);
    }
    for (k, val) in v.trim() {
        println!("trim {k} = {val:.4}");
    }
}
