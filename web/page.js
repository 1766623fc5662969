// The page around one course step: it starts the module (course.js) on the canvas with the
// step's program name and the address's options, and gives the module what a browser has and a
// desktop window does not (downloads, full screen, the address bar, a file picker). The step
// itself, its keys and its overlays are the C++ shell's (common/shell/web/run_web.cpp).
"use strict";

// ?lang=en and ?keys=... as the desktop programs' --lang and --keys.
function radArguments() {
  const query = new URLSearchParams(location.search);
  const args = [];
  const lang = query.get("lang");
  if (lang) args.push("--lang", lang);
  const keys = query.get("keys");
  if (keys) args.push("--keys", keys);
  // ?still: as the desktop's offscreen twin (the keys' work done before the frame, no
  // animation), for the tests that compare the page with it
  if (query.has("still")) args.push("--still");
  return args;
}

var Module = {
  canvas: document.getElementById("canvas"),
  thisProgram: radProgram,
  arguments: radArguments(),
  print: (text) => console.log(text),
  printErr: (text) => console.error(text),
  onAbort: (what) => radShowError("the module stopped: " + what),
};

// A refusal of the module (bad keys, a bad scene file) in a line on the page, not only in the
// console; it goes away on the next key.
function radShowError(text) {
  const line = document.getElementById("error");
  line.textContent = text;
  line.hidden = false;
}
window.addEventListener("keydown", () => { document.getElementById("error").hidden = true; },
                        true);

// The module drew a step's first frame ("computing…"): the address, the title and the picker
// follow the step, so a reload or a shared link opens the step shown.
function radStepShown(program, title) {
  document.getElementById("loading").hidden = true;
  document.title = title;
  const query = new URLSearchParams(location.search);
  query.delete("keys"); // keys are for the step the page opened, once
  query.delete("still");
  const search = query.toString();
  history.replaceState(null, "", program + ".html" + (search ? "?" + search : ""));
  radProgram = program;
  document.getElementById("open").hidden = program !== "11_scenes";
}

function radQuit() { location.href = "index.html"; }

function radToggleFullScreen() {
  if (document.fullscreenElement) document.exitFullscreen();
  else document.documentElement.requestFullscreen().catch(() => {});
}

function radDownload(name, bytes) {
  const link = document.createElement("a");
  link.href = URL.createObjectURL(new Blob([bytes.slice()], { type: "image/png" }));
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

// A scene given to the page (dropped on it or picked): every file written into the module's
// file system under /scenes, so that the OBJ finds its MTL by name, then the OBJ opened by the
// step through the suite's own loader.
async function radOpenFiles(files) {
  const list = Array.from(files);
  const obj = list.find((f) => f.name.toLowerCase().endsWith(".obj"));
  if (!obj) {
    radShowError(list.length ? "no .obj among the files given (" +
                 list.map((f) => f.name).join(", ") + "): give the OBJ with its MTL"
                             : "no file given");
    return;
  }
  try { FS.mkdir("/scenes"); } catch (e) { /* already there */ }
  for (const f of list) {
    FS.writeFile("/scenes/" + f.name, new Uint8Array(await f.arrayBuffer()));
  }
  Module.ccall("rad_web_open", "number", ["string"], ["/scenes/" + obj.name]);
  document.getElementById("canvas").focus();
}

document.querySelector("#open input").addEventListener("change", (e) => {
  radOpenFiles(e.target.files);
  e.target.value = "";
});
document.body.addEventListener("dragover", (e) => {
  e.preventDefault();
  document.body.classList.add("dragging");
});
document.body.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
document.body.addEventListener("drop", (e) => {
  e.preventDefault();
  document.body.classList.remove("dragging");
  radOpenFiles(e.dataTransfer.files);
});
