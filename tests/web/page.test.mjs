// The browser page's tests (scripts/web-test runs them): the page built by make web,
// served on localhost, in headless Chromium (WebGL2 on SwiftShader) driven by
// puppeteer-core with real mouse moves, clicks and keys.
//
//   node page.test.mjs URL PARKFX OUTDIR [FILTER]
//
// URL: the served build/web/index.html; PARKFX: the native binary, whose llvmpipe renders
// the page's images are compared with; OUTDIR: where images of failures go. Each test
// fails on any console error, page error or WebGL warning.

import fs from "node:fs";
import path from "node:path";
import {spawnSync} from "node:child_process";
import {PNG} from "pngjs";
import {decode, launchBrowser, nextFrames, openPage, output} from "./browser.mjs";

const [baseUrl, parkfx, outDir, filter] = process.argv.slice(2);
fs.mkdirSync(outDir, {recursive: true});

// Two rasterisers, the same maths: SwiftShader and llvmpipe agree on every pixel but where
// their rounding differs: edges (coverage), texture level of detail at grazing angles and
// the last bit of 8-bit encoding. Measured over every preset at 256x192 the mean absolute
// difference per channel (0..255) is at most 1.0 and at most 0.3 % of pixels differ by more
// than 24 levels (a visible difference); the limits leave room for a browser update and are
// below what turning off shadows, the subtlest technique but bloom, does (1.3, 1.9 %).
// Bloom at its preset's strength is under them too, so each technique's preset is also
// checked to be nearer the native render with the technique than without it.
const kMaxMean = 1.5;
const kMaxFarFraction = 0.01;
const kSize = {width: 256, height: 192};
const kTestSeconds = 300; // a test that hangs fails, and the others still run

const browser = await launchBrowser();
const open = (fragment, options = {}) =>
  openPage(browser, `${baseUrl}#${fragment}`, {width: kSize.width, height: kSize.height,
                                               ...options});

let failures = 0;
const results = [];

/// Mean absolute difference per channel and the share of pixels off by more than 24.
function compare(a, b) {
  if (a.width !== b.width || a.height !== b.height) {
    return {mean: Infinity, far: 1};
  }
  let sum = 0;
  let far = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let worst = 0;
    for (let c = 0; c < 3; ++c) {
      const d = Math.abs(a.data[i + c] - b.data[i + c]);
      sum += d;
      worst = Math.max(worst, d);
    }
    if (worst > 24) ++far;
  }
  const pixels = a.width * a.height;
  return {mean: sum / (3 * pixels), far: far / pixels};
}

/// The image's gradient energy inside the box (x0, y0, x1, y1), top-left origin.
function sharpness(img, x0, y0, x1, y1) {
  let e = 0;
  const at = (x, y) => {
    const i = 4 * (y * img.width + x);
    return img.data[i] + img.data[i + 1] + img.data[i + 2];
  };
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      e += Math.abs(at(x + 1, y) - at(x, y)) + Math.abs(at(x, y + 1) - at(x, y));
    }
  }
  return e;
}

/// The native llvmpipe render of `args` at kSize; `emulate`: what PARKFX_GL_EMULATE takes
/// away from the driver.
function nativeRender(args, name, emulate = "") {
  const file = path.join(outDir, name + "-native.png");
  const env = {...process.env};
  if (emulate) env.PARKFX_GL_EMULATE = emulate;
  const r = spawnSync(parkfx, ["render", "--size", `${kSize.width}x${kSize.height}`, ...args,
                               "-o", file], {encoding: "utf8", env});
  if (r.status !== 0) throw new Error(`native render failed: ${r.stderr}`);
  return decode(fs.readFileSync(file));
}

function save(img, name) {
  const png = new PNG({width: img.width, height: img.height});
  img.data.copy(png.data);
  fs.writeFileSync(path.join(outDir, name + ".png"), PNG.sync.write(png));
}

async function test(name, body) {
  if (filter && !name.includes(filter)) return;
  const started = Date.now();
  let timer;
  const limit = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`not done after ${kTestSeconds} s`)),
                       kTestSeconds * 1000);
  });
  try {
    await Promise.race([body(), limit]);
    results.push(`ok    ${name} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
  } catch (e) {
    ++failures;
    results.push(`FAIL  ${name}: ${e.message}`);
    for (const p of await browser.pages()) await p.close().catch(() => {});
  } finally {
    clearTimeout(timer);
  }
  console.log(results[results.length - 1]);
}

function check(condition, message) {
  if (!condition) throw new Error(message);
}

function clean(problems, what) {
  check(problems.length === 0, `${what}: ${problems.slice(0, 3).join(" | ")}`);
}

async function renderMatches(name, fragment, nativeArgs, frames, {setup = null, emulate = "",
                                                               notes = null} = {}) {
  const {page, problems} = await open(fragment, {frames, setup});
  const web = await output(page);
  const noted = await page.evaluate(() => Module.page.notes());
  await page.close();
  clean(problems, name);
  if (notes) check(noted.includes(notes), `the panel does not note "${notes}": "${noted}"`);
  const native = nativeRender(nativeArgs, name, emulate);
  const d = compare(web, native);
  if (d.mean > kMaxMean || d.far > kMaxFarFraction) {
    save(web, name + "-web");
    throw new Error(`differs from the native render: mean ${d.mean.toFixed(2)} (at most ` +
                    `${kMaxMean}), ${(100 * d.far).toFixed(2)} % of pixels over 24 levels (at ` +
                    `most ${100 * kMaxFarFraction} %); images in ${outDir}`);
  }
  return {d, web};
}

// --- every preset --------------------------------------------------------------------------

const presets = JSON.parse(spawnSync(parkfx, ["list", "--json"], {encoding: "utf8"}).stdout)
                    .presets.map((p) => p.name);
const framesOf = (name) => {
  const file = spawnSync(parkfx, ["list", "--json"], {encoding: "utf8"});
  return JSON.parse(file.stdout).presets.find((p) => p.name === name).frames || 1;
};
const techniques = ["fisheye", "glass", "dof", "hatching", "paint", "shadows", "relief", "ssao",
                    "bloom"];
for (const preset of presets) {
  await test(`preset ${preset} renders as natively`, async () => {
    const frames = framesOf(preset);
    const args = ["--preset", preset, "--frames", String(frames)];
    const {d, web} = await renderMatches(
        `preset-${preset}`, `preset=${preset}&frames=${frames}&size=${kSize.width}x${kSize.height}`,
        args, frames);
    let line = `      ${preset}: mean ${d.mean.toFixed(2)}, ${(100 * d.far).toFixed(2)} % over 24`;
    const technique = techniques.find((t) => preset === t || preset.startsWith(t + "-"));
    if (technique) {
      const without = compare(web, nativeRender([...args, "--set", `${technique}.enabled=false`],
                                                `preset-${preset}-without`));
      check(d.mean < without.mean,
            `the page's ${preset} is no nearer the native render with ${technique} (mean ` +
            `${d.mean.toFixed(2)}) than without it (${without.mean.toFixed(2)})`);
      line += `; without ${technique}: mean ${without.mean.toFixed(2)}`;
    }
    results.push(line);
  });
}

// --- the URL ---------------------------------------------------------------------------------

await test("a URL with a preset, parameters and a camera opens that view", async () => {
  const camera = "4.00,2.00,12.00,-20.00,-5.00";
  await renderMatches("url", `preset=glass&glass.mode=per-pixel&glass.dispersion=0.2&camera=${camera}` +
                      `&size=${kSize.width}x${kSize.height}`,
                      ["--preset", "glass", "--set", "glass.mode=per-pixel",
                       "--set", "glass.dispersion=0.2", "--camera", camera], 1);
});

await test("a URL with bad values shows what is wrong and still renders the rest", async () => {
  const {page, problems} = await open(
      `preset=glass&glass.dispersion=7&no.such=1&camera=1,2&render_scale=9` +
      `&glass.mode=per-pixel` +
      `&size=${kSize.width}x${kSize.height}`);
  const text = await page.$eval("#messages", (e) => e.style.display === "none" ? "" : e.textContent);
  check(text.includes("glass.dispersion") && text.includes("[0, 0.3]"),
        `the message does not name glass.dispersion and its range: "${text}"`);
  check(text.includes("no.such"), `the message does not name the unknown key: "${text}"`);
  check(text.includes("camera"), `the message does not name the camera: "${text}"`);
  check(text.includes("render_scale") && text.includes("0.5, 0.75, 1"),
        `the message does not name render_scale and its values: "${text}"`);
  check(await page.evaluate(() => Module.page.value("glass.mode")) === "per-pixel",
        "the good value after the bad ones was not applied");
  const img = await output(page);
  await page.close();
  // The expected console errors are the messages themselves.
  check(problems.every((p) => p.startsWith("parkfx: in the URL")), problems.join(" | "));
  const lit = img.data.filter((v, i) => i % 4 !== 3 && v > 20).length;
  check(lit > img.width * img.height, "the page did not render after the bad values");
});

await test("the URL follows the view so that it can be sent as a link", async () => {
  // Opened with no preset and a changed parameter: the page writes the default preset, the
  // camera and the change into the URL.
  const {page, problems} = await open(`size=${kSize.width}x${kSize.height}&dof.s=0.003`);
  const hash = await (await page.waitForFunction(
      () => location.hash.includes("preset=park") && location.hash.includes("camera=") &&
            location.hash, {timeout: 20000})).jsonValue();
  await page.close();
  clean(problems, "url");
  check(hash.includes("dof.s=0.003"), `the URL lost the changed parameter: ${hash}`);
});

// --- the screen ------------------------------------------------------------------------------

/// The height in canvas pixels of the panel's "light" header, once drawn.
async function rowHeight(page) {
  await page.evaluate(() => Module.page.recordItems(true));
  const handle = await page.waitForFunction(() => Module.page.item("group:light") || false,
                                            {timeout: 60000, polling: 200});
  const [, y0, , y1] = (await handle.jsonValue()).split(",").map(Number);
  return y1 - y0;
}

await test("the canvas draws at the device's pixels times the render scale", async () => {
  // The panel is scaled with the canvas: its rows are as tall in CSS pixels at every ratio.
  const panelRows = [];
  {
    const {page} = await open("preset=park&size=320x240");
    panelRows.push(["a pixel ratio of 1", await rowHeight(page)]);
    await page.close();
  }
  for (const [fragment, expected] of [["preset=park&size=320x240", 640],
                                      ["preset=park&size=320x240&render_scale=0.75", 480]]) {
    const {page, problems} = await open(fragment, {
      setup: (p) => p.setViewport({width: 640, height: 480, deviceScaleFactor: 2})});
    await nextFrames(page, 1);
    const canvas = await page.$eval("#canvas", (c) => [c.width, c.height, c.clientWidth]);
    const img = await output(page);
    panelRows.push([fragment, await rowHeight(page)]);
    await page.close();
    clean(problems, fragment);
    check(canvas[0] === expected && canvas[1] === expected * 3 / 4 && canvas[2] === 320,
          `${fragment} at a pixel ratio of 2: the canvas is ${canvas[0]}x${canvas[1]} pixels, ` +
          `${canvas[2]} CSS pixels wide (expected ${expected}x${expected * 3 / 4}, 320)`);
    check(img.width === expected, `the renderer drew ${img.width} pixels wide, not ${expected}`);
  }
  results.push(`      panel rows (canvas pixels): ${panelRows.map(([w, r]) => `${r} at ${w}`)
                                                    .join(", ")}`);
  const [[, one], ...others] = panelRows;
  for (const [what, rows] of others) {
    const ratio = rows / one * 320 / (what.includes("0.75") ? 480 : 640);
    check(Math.abs(ratio - 1) < 0.15,
          `the panel's rows are ${rows} pixels at ${what}, ${one} at a pixel ratio of 1: not ` +
          `scaled with the canvas`);
  }
});

// --- the panel, keys and mouse ------------------------------------------------------------

/// Clicks the middle of the widget the panel drew under `name` (canvas pixels = CSS pixels at
/// a device pixel ratio of 1), once drawn; scrolls the panel with the wheel, as a user
/// would, while the widget is below the canvas's bottom edge.
async function clickItem(page, name) {
  const box = await (await page.$("#canvas")).boundingBox();
  for (let tries = 0; tries < 30; ++tries) {
    const handle = await page.waitForFunction(
        (n) => Module.page.item(n) || false, {timeout: 60000, polling: 200}, name);
    const [x0, y0, x1, y1] = (await handle.jsonValue()).split(",").map(Number);
    if (y0 >= 0 && y1 <= box.height) {
      await page.mouse.click(box.x + (x0 + x1) / 2, box.y + (y0 + y1) / 2);
      return;
    }
    await page.mouse.move(box.x + (x0 + x1) / 2, box.y + box.height / 2);
    await page.mouse.wheel({deltaY: y1 > box.height ? 120 : -120});
    await nextFrames(page, 2);
  }
  throw new Error(`the panel's ${name} never came into view`);
}

await test("a parameter changed in the panel changes the image", async () => {
  const {page, problems} = await open(`preset=park&size=640x480`, {width: 640, height: 480});
  await page.evaluate(() => Module.page.recordItems(true));
  const before = await output(page);
  await clickItem(page, "group:light");
  await clickItem(page, "light.sun");
  await page.waitForFunction(() => Module.page.value("light.sun") === "true", {timeout: 60000});
  await nextFrames(page, 2);
  const after = await output(page);
  await page.close();
  clean(problems, "panel");
  check(compare(before, after).mean > 1, "switching the sun on in the panel changed nothing");
});

await test("R starts the paint again", async () => {
  const {page, problems} = await open(`preset=paint&size=${kSize.width}x${kSize.height}`,
                                      {frames: 12});
  const steps = await page.evaluate(() => Module.page.stat("paint.steps"));
  check(steps >= 10, `the paint ran ${steps} steps`);
  await page.focus("#canvas");
  await page.keyboard.press("KeyR");
  await page.waitForFunction((s) => Module.page.stat("paint.steps") < s, {timeout: 30000}, steps);
  await page.close();
  clean(problems, "paint");
});

await test("the focus follows the mouse to a near and a far object", async () => {
  // The dof preset at 256x192: the near orange sphere (6 m) left, the trees on the far
  // edge of the lawn (about 60 m) right.
  const {page, problems} = await open(`preset=dof&size=${kSize.width}x${kSize.height}`);
  const box = await (await page.$("#canvas")).boundingBox();
  const near = {x: 42, y: 90};
  const far = {x: 222, y: 91};
  const focusOn = async (p) => {
    await page.mouse.move(box.x + p.x, box.y + p.y);
    await nextFrames(page, 3);
    return output(page);
  };
  const a = await focusOn(near);
  const b = await focusOn(far);
  await page.close();
  clean(problems, "dof");
  save(a, "focus-near");
  save(b, "focus-far");
  // The sphere with its stone block, and the far trees: boxes around their outlines (the
  // blur's sampling grain makes a smooth surface's inside a poor measure).
  const nearBox = [22, 72, 62, 134];
  const farBox = [212, 72, 252, 92];
  check(sharpness(a, ...nearBox) > 1.2 * sharpness(b, ...nearBox),
        "the near sphere is not sharper with the mouse on it");
  check(sharpness(b, ...farBox) > 1.2 * sharpness(a, ...farBox),
        "the far trees are not sharper with the mouse on them");
});

// --- the user's files ---------------------------------------------------------------------

await test("a PNG opened through the picker shows on the paint wall", async () => {
  const file = path.join(outDir, "stripes.png");
  const png = new PNG({width: 64, height: 32});
  for (let y = 0; y < 32; ++y) {
    for (let x = 0; x < 64; ++x) {
      const v = (x >> 3) % 2 === 0 ? 255 : 0;
      png.data.set([v, v, v, 255], 4 * (y * 64 + x));
    }
  }
  fs.writeFileSync(file, PNG.sync.write(png));
  const {page, problems} = await open(`preset=paint&size=${kSize.width}x${kSize.height}`);
  const input = await page.$("#file");
  await input.uploadFile(file);
  await page.waitForFunction(() => Module.page.value("paint.image").startsWith("/uploads/"),
                             {timeout: 30000});
  await nextFrames(page, 2);
  const web = await output(page);
  const message = await page.$eval("#text", (e) => e.textContent);
  await page.close();
  clean(problems, "upload");
  check(message.includes("opened stripes.png"), `no word of the opened file: "${message}"`);
  const before = nativeRender(["--preset", "paint"], "paint-default");
  const stripes = nativeRender(["--preset", "paint", "--set", `paint.image=${file}`, "--frames",
                                "1"], "paint-stripes");
  check(compare(web, before).mean > 2 * compare(web, stripes).mean,
        "the wall does not show the opened image");
});

await test("an OBJ opened through the picker goes into the glass", async () => {
  const file = path.join(outDir, "box.obj");
  const v = [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
             [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]];
  const f = [[1, 3, 2], [1, 4, 3], [5, 6, 7], [5, 7, 8], [1, 2, 6], [1, 6, 5],
             [2, 3, 7], [2, 7, 6], [3, 4, 8], [3, 8, 7], [4, 1, 5], [4, 5, 8]];
  fs.writeFileSync(file, v.map((p) => `v ${p.join(" ")}`).concat(
                             f.map((t) => `f ${t.join(" ")}`)).join("\n") + "\n");
  const {page, problems} = await open(`preset=glass&size=${kSize.width}x${kSize.height}`);
  const input = await page.$("#file");
  await input.uploadFile(file);
  await page.waitForFunction(() => Module.page.value("glass.model").startsWith("/uploads/"),
                             {timeout: 30000});
  await nextFrames(page, 2);
  const web = await output(page);
  await page.close();
  clean(problems, "obj");
  const before = nativeRender(["--preset", "glass"], "glass-default");
  const box = nativeRender(["--preset", "glass", "--set", `glass.model=${file}`], "glass-box");
  check(compare(web, before).mean > 2 * compare(web, box).mean,
        "the glass does not show the opened model");
});

await test("a file that is neither an image nor a model is refused with a message", async () => {
  const file = path.join(outDir, "notes.txt");
  fs.writeFileSync(file, "not an image");
  const {page, problems} = await open(`preset=park&size=${kSize.width}x${kSize.height}`);
  const input = await page.$("#file");
  await page.$eval("#file", (e) => e.removeAttribute("accept"));
  await input.uploadFile(file);
  await page.waitForFunction(() => document.getElementById("text").textContent.includes("notes.txt"),
                             {timeout: 30000});
  const message = await page.$eval("#text", (e) => e.textContent);
  await page.close();
  check(message.includes("neither an image"), `"${message}"`);
  check(problems.every((p) => p.includes("notes.txt")), problems.join(" | "));
});

// --- what the browser lacks ----------------------------------------------------------------

/// A page script that hides the WebGL2 extension `name`, as a browser without it would.
const withoutExtension = (name) => async (page) => {
  await page.evaluateOnNewDocument((hidden) => {
    const proto = WebGL2RenderingContext.prototype;
    const get = proto.getExtension;
    const list = proto.getSupportedExtensions;
    proto.getExtension = function(n) { return n === hidden ? null : get.call(this, n); };
    proto.getSupportedExtensions = function() {
      return list.call(this).filter((n) => n !== hidden);
    };
  }, name);
};

// Each technique's fallback against the native build's (PARKFX_GL_EMULATE), and the note.
for (const [extension, emulate, preset, note] of [
    ["OES_texture_float_linear", "no-float-linear", "shadows-vsm", "no linear filtering"],
    ["OES_texture_float_linear", "no-float-linear", "paint", "no linear filtering"],
    ["WEBGL_clip_cull_distance", "no-clip-distance", "fisheye", "no clip distances"]]) {
  await test(`without ${extension} ${preset} uses its fallback and says so`, async () => {
    const frames = framesOf(preset);
    await renderMatches(`${preset}-without-${extension}`,
                        `preset=${preset}&frames=${frames}&size=${kSize.width}x${kSize.height}`,
                        ["--preset", preset, "--frames", String(frames)], frames,
                        {setup: withoutExtension(extension), emulate, notes: note});
  });
}

for (const [what, patch, expected] of [
    ["WebGL2", () => {
       const get = HTMLCanvasElement.prototype.getContext;
       HTMLCanvasElement.prototype.getContext = function(kind, ...rest) {
         return kind === "webgl2" ? null : get.call(this, kind, ...rest);
       };
     }, "no WebGL2"],
    ["float render targets", () => {
       const get = WebGL2RenderingContext.prototype.getExtension;
       WebGL2RenderingContext.prototype.getExtension = function(name) {
         return name === "EXT_color_buffer_float" ? null : get.call(this, name);
       };
     }, "EXT_color_buffer_float"]]) {
  await test(`without ${what} the page says what is missing`, async () => {
    const page = await browser.newPage();
    await page.evaluateOnNewDocument(patch);
    await page.goto(`${baseUrl}#preset=park`);
    await page.waitForFunction(() => document.getElementById("messages").style.display === "block",
                               {timeout: 60000});
    const text = await page.$eval("#text", (e) => e.textContent);
    const running = await page.evaluate(() => !!(window.Module && Module.page));
    await page.close();
    check(text.includes(expected), `"${text}"`);
    check(!running, "the renderer was started anyway");
  });
}

await browser.close();
console.log(results.filter((r) => r.startsWith("      ")).join("\n"));
console.log(`${failures === 0 ? "all passed" : failures + " failed"}`);
process.exit(failures === 0 ? 0 : 1);
