// A static server for the published folder, on 127.0.0.1 only: what scripts/web runs to show
// the course and what the browser tests load the pages from. The folder needs no server-side
// code; this one only sends each file with its type (WebAssembly's compiles while it streams
// only when sent as application/wasm). The pages use one thread, so no cross-origin isolation
// headers are needed (docs/DESIGN.md, "The web shell").
//
// Usage: node serve.mjs FOLDER [PORT]   (PORT 0 or none: a free port; the URL is printed)
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";

const types = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm", ".data": "application/octet-stream", ".png": "image/png",
  ".json": "application/json", ".txt": "text/plain; charset=utf-8",
};

export function serve(folder, port = 0) {
  const root = resolve(folder);
  const server = createServer(async (request, response) => {
    try {
      const path = decodeURIComponent(new URL(request.url, "http://localhost").pathname);
      let file = normalize(join(root, path));
      if (file !== root && !file.startsWith(root + sep)) throw new Error("outside the folder");
      if ((await stat(file)).isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      response.writeHead(200, { "Content-Type": types[extname(file)] || "application/octet-stream",
                                "Cache-Control": "no-cache" });
      response.end(body);
    } catch (e) {
      response.writeHead(404, { "Content-Type": "text/plain" });
      response.end("not found\n");
    }
  });
  return new Promise((done, fail) => {
    server.on("error", fail);
    server.listen(port, "127.0.0.1", () => done(server));
  });
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [folder, port] = process.argv.slice(2);
  if (!folder) {
    console.error("usage: node serve.mjs FOLDER [PORT]");
    process.exit(2);
  }
  const server = await serve(folder, Number(port || 0));
  console.log(`The course is at http://127.0.0.1:${server.address().port}/index.html ` +
              "(Ctrl-C stops the server)");
}
