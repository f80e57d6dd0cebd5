// What the page's tests and its bench share: Debian's Chromium headless on SwiftShader, a
// page of build/web opened and waited for, its last frame read back, frames waited for.

import puppeteer from "puppeteer-core";
import {PNG} from "pngjs";

export function launchBrowser() {
  return puppeteer.launch({
    executablePath: "/usr/bin/chromium",
    headless: true,
    protocolTimeout: 240000,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
           "--window-size=1024,768"],
  });
}

export function decode(bytes) {
  const png = PNG.sync.read(Buffer.from(bytes));
  return {width: png.width, height: png.height, data: png.data};
}

/// The page at `url` in a new tab of `width` x `height` CSS pixels (at least 640x480), once
/// its first `frames` frames are drawn (or it did not start). Returns the page and the
/// problems its console reported: errors, and any line naming WebGL or a GL error.
export async function openPage(browser, url, {frames = 1, width = 640, height = 480,
                                              setup = null} = {}) {
  const page = await browser.newPage();
  await page.setViewport({width: Math.max(width, 640), height: Math.max(height, 480)});
  const problems = [];
  page.on("console", (m) => {
    const text = m.text();
    if (m.type() === "error" || /WebGL|GL_INVALID|GL ERROR/i.test(text)) problems.push(text);
  });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  if (setup) await setup(page);
  await page.goto(url);
  await page.waitForFunction(
      (n) => window.Module && Module.page && (!Module.page.running() || Module.page.frames() >= n),
      {timeout: 180000, polling: 200}, frames);
  return {page, problems};
}

/// The page's last frame, as the renderer drew it (not the canvas with the panel).
export async function output(page) {
  const b64 = await page.evaluate(() => {
    const file = Module.page.writeOutput("/tmp/output.png");
    const bytes = FS.readFile(file);
    let s = "";
    for (let i = 0; i < bytes.length; i += 0x8000) {
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    }
    return btoa(s);
  });
  return decode(Buffer.from(b64, "base64"));
}

/// Waits until the page has drawn `n` more frames.
export async function nextFrames(page, n) {
  const frame = await page.evaluate(() => Module.page.frames());
  await page.waitForFunction((f, k) => Module.page.frames() >= f + k, {timeout: 60000}, frame,
                             n);
}
