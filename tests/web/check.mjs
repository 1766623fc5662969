// The browser tests of the course's pages: Debian's chromium, headless, driven by puppeteer-core
// (which downloads no browser), on the published folder served from 127.0.0.1. What a page does
// is recorded here; what it must match is judged by the native side (tests/web/web_compare.cpp),
// which renders the same states with the offscreen twins and holds the committed references:
//
//   OUT/states.json      one entry per state: program, keys, size, what the page reported
//   OUT/<state>.png      the canvas of that state (drawn and read back by the module)
//   OUT/<state>.values   the step's numbers at full precision (Demo::values), "name value"
//   OUT/timings.json     the time each page took to its first frame, and the solve times
//
// The checks that need no native image are made here and fail the run at once: no console
// error on any page, the first frame drawn, n / p / l / h reaching the states they reach on the
// desktop (the canvas never blank in between), a bad scene dropped on step 11 shown on the page
// with the loader's message and the page still working, the index's rows naming each step as
// its page does.
//
// Usage: node check.mjs SITE_FOLDER OUT_FOLDER REFERENCE_STATES_FILE
import puppeteer from "puppeteer-core";
import { mkdir, readFile, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { serve } from "./serve.mjs";

const [site, out, statesFile] = process.argv.slice(2);
if (!site || !out || !statesFile) {
  console.error("usage: node check.mjs SITE_FOLDER OUT_FOLDER REFERENCE_STATES_FILE");
  process.exit(2);
}
await mkdir(out, { recursive: true });
const server = await serve(site);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  // WebGL2 on the CPU (no GPU here): ANGLE over SwiftShader
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
         "--no-sandbox", "--disable-dev-shm-usage"],
});

const failures = [];
function fail(what) {
  failures.push(what);
  console.log("FAIL " + what);
}

// A page of the course with its console watched: every console error is a failure unless the
// test expects it (`expected` matches it).
async function open(path, width, height, expected = null) {
  const page = await browser.newPage();
  page.errors = [];
  page.on("console", (m) => {
    if (m.type() === "error" && !(expected && expected.test(m.text()))) page.errors.push(m.text());
  });
  page.on("pageerror", (e) => page.errors.push("uncaught: " + e.message));
  await page.setViewport({ width, height });
  const started = Date.now();
  await page.goto(base + path);
  page.openedAt = started;
  return page;
}

const state = (page) =>
  page.evaluate(() => JSON.parse(Module.UTF8ToString(Module._rad_web_state())));

// Until fn(state) holds, at most `seconds`.
async function until(page, fn, seconds, what) {
  const end = Date.now() + seconds * 1000;
  for (;;) {
    let s = null;
    try {
      s = await state(page);
    } catch (e) { /* the module is still loading */ }
    if (s && fn(s)) return s;
    if (Date.now() > end) throw new Error(`${what}: not reached in ${seconds} s` +
                                          (s ? ` (state ${JSON.stringify(s).slice(0, 300)})` : ""));
    await new Promise((r) => setTimeout(r, 50));
  }
}

// The page's step settled: its first frame drawn and nothing left to compute or animate.
const settled = (page, seconds = 120) =>
  until(page, (s) => s.started && s.frames > 0 && !s.busy, seconds, "settled");

async function capture(page, name) {
  const bytes = await page.evaluate(() => {
    const path = Module.UTF8ToString(Module._rad_web_capture());
    return path ? Array.from(Module.FS.readFile(path)) : null;
  });
  if (!bytes) throw new Error(name + ": no frame to capture");
  await writeFile(join(out, name + ".png"), Buffer.from(bytes));
  const s = await state(page);
  const lines = Object.entries(s.values).map(([k, v]) => `${k} ${Number(v).toPrecision(17)}\n`);
  await writeFile(join(out, name + ".values"), lines.join(""));
  return s;
}

const recorded = [];
const timings = { firstFrame: {}, solve: {} };
const steps = (await readFile(join(site, "index.html"), "utf8"))
  .matchAll(/<tr id="step-(\d+)" data-program="([^"]+)">\s*<td class="n">\d+<\/td>\s*<td><div class="fr">([^<]*)<\/div><div class="en">([^<]*)<\/div>/g);
const table = Array.from(steps, (m) => ({ number: +m[1], program: m[2], fr: m[3], en: m[4] }));
if (table.length !== 13) fail(`index.html: ${table.length} steps in the table, not 13`);

// 1. Every page at both sizes: no console error, a first frame, the index's titles.
for (const row of table) {
  for (const [w, h] of [[1024, 768], [1920, 1080]]) {
    const name = `${row.program}-${w}x${h}`;
    try {
      // As a student opens it: the first frame drawn, the step's own work then going on
      const live = await open(row.program + ".html", w, h);
      await until(live, (s) => s.started && s.frames > 0, 60, name + " first frame");
      timings.firstFrame[name] = (Date.now() - live.openedAt) / 1000;
      await new Promise((r) => setTimeout(r, 1000)); // a second of its animation, if any
      if (live.errors.length) fail(`${name}: console errors: ${live.errors.join(" | ")}`);
      const liveTitle = await live.title();
      await live.close();
      // As the offscreen twin draws it, for the comparison
      const page = await open(row.program + ".html?still", w, h);
      await settled(page);
      const s = await capture(page, name);
      recorded.push({ name, program: row.program, keys: "", width: w, height: h });
      if (s.step !== row.number) fail(`${name}: the page runs step ${s.step}`);
      if (liveTitle !== `${row.number}. ${row.fr}`)
        fail(`${name}: the page's title is "${liveTitle}", the index says ` +
             `"${row.number}. ${row.fr}"`);
      if (page.errors.length) fail(`${name}: console errors: ${page.errors.join(" | ")}`);
      await page.close();
    } catch (e) {
      fail(`${name}: ${e.message}`);
    }
  }
}

// 2. The reference states (tests/reference/states.txt) at the references' size, keys in the
// address as --keys on the desktop.
const counts = {};
for (const line of (await readFile(statesFile, "utf8")).split("\n")) {
  if (!line || line.startsWith("#")) continue;
  const bar = line.indexOf("|");
  const program = bar < 0 ? line : line.slice(0, bar);
  const keys = bar < 0 ? "" : line.slice(bar + 1);
  counts[program] = (counts[program] || 0) + 1;
  const name = `${program}-${counts[program]}`;
  try {
    const page = await open(`${program}.html?still&keys=${encodeURIComponent(keys)}`, 960, 540);
    const t0 = Date.now();
    const done = await settled(page);
    if (["07_full_solve", "09_progressive", "12_hierarchical"].includes(program))
      timings.solve[name] = { keys, wall_s: (Date.now() - t0) / 1000, setup_s: done.setup_s };
    await capture(page, name);
    recorded.push({ name, program, keys, width: 960, height: 540, reference: name + ".png" });
    if (page.errors.length) fail(`${name}: console errors: ${page.errors.join(" | ")}`);
    await page.close();
  } catch (e) {
    fail(`${name}: ${e.message}`);
  }
}

// 3. The shared keys, pressed as a student presses them.
try {
  const page = await open("01_form_factor.html", 1024, 768);
  await settled(page);
  await page.keyboard.press("h");
  let s = await settled(page);
  if (!s.help) fail("h: the help is not shown");
  await page.keyboard.press("h");
  await page.keyboard.press("l");
  s = await settled(page);
  if (s.language !== "en") fail(`l: the language is ${s.language}, not en`);
  // n: step 2, the canvas never blank between (the next step's first frame is drawn in the
  // same callback as the key), the address follows
  await page.keyboard.press("n");
  await page.screenshot({ path: join(out, "switch-next.png") });
  recorded.push({ name: "switch-next", notBlank: true, width: 1024, height: 768 });
  s = await settled(page);
  if (s.program !== "02_hemisphere") fail(`n: step ${s.program}, not 02_hemisphere`);
  if (s.language !== "en") fail("n: the language was not kept");
  if (!page.url().endsWith("02_hemisphere.html?lang=en") && !page.url().endsWith("02_hemisphere.html"))
    fail(`n: the address is ${page.url()}`);
  await page.keyboard.press("p");
  await page.screenshot({ path: join(out, "switch-previous.png") });
  recorded.push({ name: "switch-previous", notBlank: true, width: 1024, height: 768 });
  s = await settled(page);
  if (s.program !== "01_form_factor") fail(`p: step ${s.program}, not 01_form_factor`);
  await capture(page, "01_form_factor-after-n-p-en");
  recorded.push({ name: "01_form_factor-after-n-p-en", program: "01_form_factor", keys: "l",
                  width: 1024, height: 768 });
  if (page.errors.length) fail(`keys: console errors: ${page.errors.join(" | ")}`);
  await page.close();
} catch (e) {
  fail(`keys: ${e.message}`);
}

// 4. Step 11: a malformed OBJ given through the file picker shows the loader's message on the
// page, the step keeps running, and a good scene is then taken.
try {
  const bad = join(out, "malformed.obj");
  await writeFile(bad, "# a face that names a vertex that does not exist\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  const good = join(out, "square.obj");
  await writeFile(good, "o lamp\nusemtl light\nv 0 1 0\nv 1 1 0\nv 1 1 1\nv 0 1 1\nf 4 3 2 1\n" +
                        "o floor\nusemtl grey\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 5 8 7 6\n" +
                        "mtllib square.mtl\n");
  await writeFile(join(out, "square.mtl"), "newmtl light\nKd 0 0 0\nKe 10 10 10\nnewmtl grey\nKd 0.5 0.5 0.5\n");
  // The live page, as a student has it: it keeps shooting between frames, so it never settles;
  // "still working" is frames still coming
  const page = await open("11_scenes.html", 1024, 768, /malformed\.obj/);
  await until(page, (s) => s.started && s.frames > 0, 60, "step 11 first frame");
  const input = await page.$("#open input");
  await input.uploadFile(bad);
  await until(page, (s) => s.error !== "", 20, "bad OBJ refused");
  const shown = await page.$eval("#error", (e) => (e.hidden ? "" : e.textContent));
  await writeFile(join(out, "malformed.message"), shown + "\n");
  recorded.push({ name: "malformed", message: "malformed.message", file: "malformed.obj" });
  if (!shown) fail("bad OBJ: no message on the page");
  const before = (await state(page)).frames;
  await page.keyboard.press("w");
  await until(page, (s) => s.frames > before + 2, 30, "frames after the bad OBJ");
  await input.uploadFile(good, join(out, "square.mtl"));
  const now = await until(page, (t) => t.values.user_scene === 1, 30, "good OBJ taken");
  if (now.error) fail(`good OBJ: an error stays: ${now.error}`);
  if (page.errors.length) fail(`step 11: console errors: ${page.errors.join(" | ")}`);
  await page.close();
} catch (e) {
  fail(`step 11 file: ${e.message}`);
}

// 5. The index page itself.
try {
  const page = await open("index.html", 1024, 768);
  const links = await page.$$eval("table.course a", (a) => a.map((x) => x.getAttribute("href")));
  if (links.length !== 26) fail(`index: ${links.length} links, not 26`);
  if (page.errors.length) fail(`index: console errors: ${page.errors.join(" | ")}`);
  await page.close();
} catch (e) {
  fail(`index: ${e.message}`);
}

await writeFile(join(out, "states.json"), JSON.stringify(recorded, null, 1));
await writeFile(join(out, "timings.json"), JSON.stringify(timings, null, 1));
await browser.close();
server.close();
const pages = recorded.filter((r) => r.program).length;
console.log(`web pages: ${pages} states recorded, ${failures.length} failures`);
process.exit(failures.length ? 1 : 0);
