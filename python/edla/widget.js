// The notebook widget (anywidget): the EDLA page of this kernel's loopback server in a frame.
// The page talks to Python through that server, not through the widget.
function render({ model, el }) {
  const frame = document.createElement("iframe");
  frame.title = "EDLA simulator";
  frame.allow = "fullscreen";
  frame.style.cssText = "width:100%;border:0;display:block";
  const size = () => { frame.style.height = `${model.get("height")}px`; };
  const load = () => { frame.src = model.get("src"); };
  size();
  load();
  model.on("change:height", size);
  model.on("change:src", load);
  el.appendChild(frame);
  return () => { frame.src = "about:blank"; };
}
export default { render };
