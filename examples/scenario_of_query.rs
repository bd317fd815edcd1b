//! Writes the scenario file that a web query string describes (`preset=…&speed_km_s=…`):
//! `cargo run --example scenario_of_query -- "QUERY" out.toml`. The browser test flies it
//! natively and compares the trajectory digest with the wasm build's.

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let (Some(query), Some(out)) = (args.get(1), args.get(2)) else {
        return Err("usage: scenario_of_query QUERY OUT.toml".into());
    };
    let st = edla::app::url::state_from_query(query);
    if !st.notices.is_empty() {
        return Err(st.notices.join("; "));
    }
    std::fs::write(out, st.scenario_toml()).map_err(|e| format!("{out}: {e}"))?;
    Ok(())
}
