//! The simulator's answer to every lesson task, natively, as JSON (`{"lesson/task": value}`):
//! the browser test compares the page's answers with these (the wasm build flies the same
//! bits). `cargo run --example lesson_answers`.

fn main() -> Result<(), String> {
    let manifest = edla::app::lessons::Manifest::load()?;
    let mut out = serde_json::Map::new();
    for l in &manifest.lesson {
        for t in &l.task {
            let (st, refused) = l
                .state_for(t)
                .ok_or(format!("{}: no sim {}", l.id, t.sim))?;
            if let Some(e) = refused.first() {
                return Err(format!("{}/{}: {e}", l.id, t.id));
            }
            let v = match edla::app::page_api::get(&st, &t.output)? {
                edla::app::page_api::Value::Number(x) => x,
                edla::app::page_api::Value::Text(s) => return Err(format!("{}: {s}", t.output)),
            };
            out.insert(format!("{}/{}", l.id, t.id), v.into());
        }
    }
    println!("{}", serde_json::Value::Object(out));
    Ok(())
}
