// Headless Chromium against driftless-recv --serve on a running simulated unit: the page loads,
// its plots and state update at >= 5 Hz, and a screenshot is taken.
//   node live_view_check.cjs <node_modules dir> <driftless> <driftless-recv> <chromium> <work dir>
"use strict";
const { spawn } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");

const [nodeModules, firmwareExe, recvExe, chromiumExe, workDir] = process.argv.slice(2);
const { chromium } = require(path.join(nodeModules, "playwright-core"));

const MIN_UPDATES_PER_S = 5;
const children = [];

function fail(message) {
  console.error("FAIL: " + message);
  for (const child of children) child.kill("SIGKILL");
  process.exit(1);
}

// Starts a program and resolves with the first match of `pattern` in its stdout.
function startAndWaitFor(exe, args, pattern, name) {
  return new Promise((resolve) => {
    const child = spawn(exe, args, { stdio: ["ignore", "pipe", "pipe"] });
    children.push(child);
    let out = "";
    let err = "";
    const timer = setTimeout(() => fail(`${name} did not print ${pattern} within 60 s:\n${out}\n${err}`), 60000);
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(pattern);
      if (m && timer.hasRef()) {
        clearTimeout(timer);
        timer.unref();
        resolve({ child, match: m, output: () => out, errors: () => err });
      }
    });
    child.stderr.on("data", (d) => { err += d; });
    child.on("exit", (code) => { if (timer.hasRef()) fail(`${name} exited (${code}) early:\n${out}\n${err}`); });
  });
}

function exited(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null) resolve(child.exitCode);
    else child.on("exit", (code, signal) => resolve(code === null ? signal : code));
  });
}

async function main() {
  fs.mkdirSync(workDir, { recursive: true });
  // Long enough that the unit still runs when the page is measured; it is stopped at the end.
  const unit = await startAndWaitFor(firmwareExe,
    ["--scenario", "lab", "--uncalibrated", "--serial", "pty", "--duration", "3600", "--quiet"],
    /serial: pty (\S+)/, "driftless");
  const recv = await startAndWaitFor(recvExe, [unit.match[1], "--serve", "0", "--out", path.join(workDir, "run")],
    /live view at (http:\/\/\S+)/, "driftless-recv");
  const url = recv.match[1];
  console.log("page: " + url);

  const browser = await chromium.launch({
    executablePath: chromiumExe,
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync"],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1800 } });
    const pageErrors = [];
    page.on("pageerror", (e) => pageErrors.push(String(e)));
    await page.goto(url);
    await page.waitForFunction(() => window.driftlessLive && window.driftlessLive.updates >= 3, null, { timeout: 30000 });

    const before = await page.evaluate(() => ({ updates: driftlessLive.updates, t: driftlessLive.state.t_s,
                                                 ms: Date.now() }));
    await page.waitForTimeout(4000);
    const after = await page.evaluate(() => ({
      updates: driftlessLive.updates, t: driftlessLive.state.t_s, ms: Date.now(),
      charts: document.querySelectorAll(".u-wrap canvas").length,
      points: driftlessLive.points,
      unitTime: document.getElementById("t_s").textContent,
      frames: document.getElementById("frames").textContent,
      badge: document.getElementById("converged").textContent,
      calibration: document.getElementById("calibration").textContent,
    }));
    const perS = (after.updates - before.updates) / ((after.ms - before.ms) / 1000);
    console.log(`updates: ${perS.toFixed(1)} per second; unit time ${before.t} -> ${after.t} s; ` +
                `points ${JSON.stringify(after.points)}; badge "${after.badge}"`);
    await page.screenshot({ path: path.join(workDir, "live_view.png"), fullPage: true });
    console.log("screenshot: " + path.join(workDir, "live_view.png"));

    if (pageErrors.length > 0) fail("the page threw: " + pageErrors.join("; "));
    if (perS < MIN_UPDATES_PER_S) fail(`${perS.toFixed(1)} updates per second, below ${MIN_UPDATES_PER_S}`);
    if (!(after.t > before.t)) fail(`the unit time did not advance (${before.t} -> ${after.t})`);
    if (after.charts !== 7) fail(`${after.charts} charts drawn, 7 expected`);
    if (!(after.points.rates > 10 && after.points.biases > 2)) fail("the plots hold no data: " + JSON.stringify(after.points));
    if (!/^\d+\.\d\d s$/.test(after.unitTime)) fail(`unit time shows "${after.unitTime}"`);
    if (!(Number(after.frames) > 0)) fail(`frames shows "${after.frames}"`);
    if (after.calibration !== "uncalibrated") fail(`calibration shows "${after.calibration}" for an uncalibrated unit`);
    if (!/^(converged|converging: σ )/.test(after.badge)) fail(`the converged indicator shows "${after.badge}"`);
  } finally {
    await browser.close();
  }

  recv.child.kill("SIGTERM");
  const recvStatus = await exited(recv.child);
  unit.child.kill("SIGTERM");
  await exited(unit.child);
  if (recvStatus !== 0) fail(`driftless-recv ended with ${recvStatus} after SIGTERM:\n${recv.output()}\n${recv.errors()}`);
  if (!/interrupted|terminated/.test(recv.output())) fail("driftless-recv did not report how it ended:\n" + recv.output());
  console.log("ok");
}

main().catch((e) => fail(e.stack || String(e)));
