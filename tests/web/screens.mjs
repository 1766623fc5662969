// The screenshots of the course in a browser (docs/screens/web/): the index page and three
// steps, each at 1024x768 and 1920x1080, as headless chromium shows them, the page whole (the
// canvas with the page's own controls). Look at each before committing it.
//
// Usage: node screens.mjs SITE_FOLDER OUT_FOLDER
import puppeteer from "puppeteer-core";
import { mkdir } from "node:fs/promises";
import { join } from "node:path";
import { serve } from "./serve.mjs";

const [site, out] = process.argv.slice(2);
await mkdir(out, { recursive: true });
const server = await serve(site);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium", headless: true,
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
         "--no-sandbox", "--disable-dev-shm-usage"],
});
const shots = [["index", "index.html", 0], ["06_hemicube_row", "06_hemicube_row.html", 3],
               ["11_scenes", "11_scenes.html", 8], ["13_two_pass", "13_two_pass.html", 25]];
for (const [name, path, seconds] of shots) {
  for (const [w, h] of [[1024, 768], [1920, 1080]]) {
    const page = await browser.newPage();
    await page.setViewport({ width: w, height: h });
    await page.goto(base + path);
    if (seconds) {
      // the first frame, then the step's own work for a while, as a student sees it
      await page.waitForFunction(
        () => typeof Module !== "undefined" && Module._rad_web_state &&
              JSON.parse(Module.UTF8ToString(Module._rad_web_state())).frames > 0,
        { timeout: 60000, polling: 100 });
      await new Promise((r) => setTimeout(r, seconds * 1000));
    }
    await page.screenshot({ path: join(out, `${name}-${w}x${h}.png`) });
    await page.close();
    console.log(`${name}-${w}x${h}.png`);
  }
}
await browser.close();
server.close();
