// The page's figures for docs/web.md (scripts/web-test --bench): per preset, the frame time
// in headless Chromium (SwiftShader) beside the native llvmpipe build's in the same run, and
// the page's start from opening to the first frame.
//
//   node bench.mjs URL PARKFX [WxH] [FRAMES] [SHOTS]
//
// Page: a canvas of WxH CSS pixels at a pixel ratio of 1, 3 frames of warm-up, then FRAMES
// frames: the median time between frames (what the user sees, capped by the display's rate)
// and the median of the passes' GPU timers' sum. Native: `parkfx bench` at the same size and
// frames, its median GPU frame. Start-up: a fresh browser profile (nothing cached), the park.
// SHOTS: a folder for screenshots of the whole page (canvas and panel), one per preset.

import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import {spawnSync} from "node:child_process";
import {launchBrowser, openPage} from "./browser.mjs";

const [baseUrl, parkfx, size = "800x600", framesArg = "10", shots] = process.argv.slice(2);
if (shots) fs.mkdirSync(shots, {recursive: true});
const [width, height] = size.split("x").map(Number);
const frames = Number(framesArg);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const ms = (v) => (v < 0 ? "-" : v.toFixed(1));

const browser = await launchBrowser();
const list = JSON.parse(spawnSync(parkfx, ["list", "--json"], {encoding: "utf8"}).stdout);

// The start, cold: download, compile (the runtime ready), the renderer (context, shaders,
// park), the first frame.
{
  const context = await browser.createBrowserContext();
  const {page} = await openPage(context, `${baseUrl}#preset=park&size=${size}`, {width, height});
  const t = await page.evaluate(() => {
    const files = performance.getEntriesByType("resource")
                      .filter((e) => /index\.(js|wasm|data)$/.test(e.name));
    return {
      downloaded: Math.max(...files.map((e) => e.responseEnd)),
      bytes: files.map((e) => [e.name.replace(/.*\//, ""), e.encodedBodySize || e.transferSize]),
      ...Module.timings,
      shaders: Module.page.startupMs("shaders"),
      park: Module.page.startupMs("park"),
    };
  });
  await context.close();
  console.log(`start (park, ${size}, ms since opening): downloaded ${ms(t.downloaded)}, ` +
              `runtime ready ${ms(t.runtimeReady)}, renderer made ${ms(t.pageMade)} (shaders ` +
              `${ms(t.shaders)}, park ${ms(t.park)}), first frame ${ms(t.firstFrame)}`);
  console.log(`files: ${t.bytes.map(([n, b]) => `${n} ${(b / 1e6).toFixed(2)} MB`).join(", ")}`);
}

const json = path.join(fs.mkdtempSync(path.join(os.tmpdir(), "parkfx-bench-")), "native.json");
console.log(`\n| preset | page: between frames (ms) | page: GPU frame (ms) | native llvmpipe: ` +
            `GPU frame (ms) | page GPU / native |\n|---|---|---|---|---|`);
for (const {name} of list.presets) {
  const {page, problems} = await openPage(browser, `${baseUrl}#preset=${name}&size=${size}`,
                                          {width, height, frames: 3});
  const samples = await page.evaluate((n) => new Promise((resolve) => {
    const out = [];
    let last = Module.page.frames();
    const tick = () => {
      const f = Module.page.frames();
      if (f !== last) {
        out.push([performance.now(), Module.page.gpuFrameMs()]);
        last = f;
      }
      if (out.length > n) resolve(out); else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), frames);
  if (shots) await page.screenshot({path: path.join(shots, `page-${name}.png`)});
  await page.close();
  if (problems.length) console.error(`${name}: ${problems.join(" | ")}`);
  const between = median(samples.slice(1).map((s, i) => s[0] - samples[i][0]));
  const gpu = median(samples.slice(1).map((s) => s[1]));
  const r = spawnSync(parkfx, ["bench", "--preset", name, "--size", size, "--frames",
                               String(frames), "--warmup", "3", "--no-limits", "--json", json],
                      {encoding: "utf8"});
  if (r.status !== 0) throw new Error(`native bench failed: ${r.stderr}`);
  const native = JSON.parse(fs.readFileSync(json, "utf8")).presets[0].gpu_frame_ms.median;
  console.log(`| ${name} | ${ms(between)} | ${ms(gpu)} | ${ms(native)} | ` +
              `${gpu > 0 ? (gpu / native).toFixed(2) : "-"} |`);
}
await browser.close();
