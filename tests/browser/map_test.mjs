// The live map in headless Chromium: a uavrouted of its own with --http,
// changes streamed through the JSON-RPC protocol, and the page checked to
// follow them — routes drawn from each UAV's position through its stops,
// UAV markers where the UAVs are, the figures of routes.get — and to come
// back by itself after the server restarts; then the geographic demo
// scenario, replayed change by change, drawn in lon/lat. Every wait has a
// deadline: a page that stops updating fails the test.
//   node map_test.mjs UAVROUTED WORKDIR SCENARIO.jsonl [SCREENSHOT.png] [CHROMIUM]
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import fs from "node:fs";
import net from "node:net";
import path from "node:path";

const [uavrouted, work, scenario, screenshot, browserPath] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(work), "package.json"));
const { chromium } = require("playwright-core");
const deadlineMs = 15000;
let failures = 0, passes = 0;

function check(ok, what) {
  if (ok) { passes++; } else { failures++; console.error("FAILED: " + what); }
}

function freePort() {
  return new Promise((resolve) => {
    const s = net.createServer().listen(0, "127.0.0.1", () => {
      const p = s.address().port;
      s.close(() => resolve(p));
    });
  });
}

function startServer(rpcPort, httpPort, data) {
  const child = spawn(uavrouted, ["--listen", `127.0.0.1:${rpcPort}`, "--http", `127.0.0.1:${httpPort}`,
                                  "--data", data, "--no-fsync"], {stdio: ["ignore", "pipe", "pipe"]});
  let err = "";
  child.stderr.on("data", (d) => { err += d; });
  return new Promise((resolve, reject) => {
    let out = "";
    child.stdout.on("data", (d) => {
      out += d;
      if (out.includes("listening on")) resolve(child);
    });
    child.on("exit", (code) => reject(new Error(`uavrouted exited ${code}: ${err}`)));
  });
}

class Rpc {
  constructor(port) { this.port = port; this.next = 1; this.waiting = new Map(); this.buf = ""; }
  open() {
    return new Promise((resolve, reject) => {
      this.sock = net.connect(this.port, "127.0.0.1", resolve);
      this.sock.on("error", reject);
      this.sock.on("data", (d) => {
        this.buf += d;
        let i;
        while ((i = this.buf.indexOf("\n")) >= 0) {
          const msg = JSON.parse(this.buf.slice(0, i));
          this.buf = this.buf.slice(i + 1);
          const w = this.waiting.get(msg.id);
          if (!w) continue;
          this.waiting.delete(msg.id);
          msg.error ? w.reject(new Error(JSON.stringify(msg.error))) : w.resolve(msg.result);
        }
      });
    });
  }
  call(method, params) {
    const id = this.next++;
    this.sock.write(JSON.stringify({jsonrpc: "2.0", id, method, params}) + "\n");
    return new Promise((resolve, reject) => this.waiting.set(id, {resolve, reject}));
  }
  close() { this.sock.destroy(); }
}

async function until(what, f) {
  const end = Date.now() + deadlineMs;
  let last;
  while (Date.now() < end) {
    last = await f();
    if (last) return last;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error("the page did not follow within " + deadlineMs / 1000 + " s: " + what);
}

const near = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-6;

// The page and the server agree on one version: compare what is drawn.
async function agrees(page, rpc, mission, positions) {
  return until(`mission ${mission} drawn as the server serves it`, async () => {
    const served = await rpc.call("routes.get", {mission});
    const s = await page.evaluate(() => window.uavmap.state());
    if (s.selected !== mission || s.version !== served.version) return null;
    return {served, s};
  }).then(({served, s}) => {
    const flying = served.routes.filter((r) => r.sequence.length > 0);
    check(s.routes.filter((r) => r.points.length > 1).length >= flying.length,
          `one line per flying UAV (${s.routes.length} drawn, ${flying.length} fly)`);
    for (const r of flying) {
      const line = s.routes.find((d) => d.uav === r.uav);
      check(line && near(line.points[0], positions[r.uav]), `${r.uav}'s line starts at the UAV`);
      let next = 0;
      for (const p of line ? line.points : []) {
        if (next < r.sequence.length && near(p, positions[r.sequence[next]])) next++;
      }
      check(next === r.sequence.length, `${r.uav}'s line passes its ${r.sequence.length} stops in order`);
    }
    for (const u of s.uavs) check(near(u.at, positions[u.id]), `${u.id}'s marker at its position`);
    check(Number(s.figures.version) === served.version, "the version shown");
    check(Math.abs(parseFloat(s.figures.cost.replace(/,/g, "")) - served.cost) < 0.1, "the cost shown");
    check(Math.abs(parseFloat(s.figures.bound.replace(/,/g, "")) - served.lower_bound) < 0.1,
          "the lower bound shown");
    return s;
  });
}

async function main() {
  const [rpcPort, httpPort] = [await freePort(), await freePort()];
  const data = fs.mkdtempSync(path.join(path.resolve(work), "data-"));
  let server = await startServer(rpcPort, httpPort, data);
  let rpc = new Rpc(rpcPort);
  await rpc.open();
  const browser = await chromium.launch({executablePath: browserPath || "/usr/bin/chromium",
                                         args: ["--no-sandbox", "--headless=new"]});
  try {
    const page = await browser.newPage({viewport: {width: 1200, height: 800}});
    page.on("pageerror", (e) => check(false, "page error: " + e.message));
    const positions = {a: [0, 0], b: [1500, 0], d1: [300, 400], d2: [900, 700], d3: [1400, 900],
                       d4: [200, 1100]};
    await rpc.call("mission.create", {mission: "field",
      uavs: [{id: "a", x: 0, y: 0, heading: 0, turn_radius: 50},
             {id: "b", x: 1500, y: 0, heading: 1.57, turn_radius: 80}],
      destinations: ["d1", "d2", "d3", "d4"].map((id) => ({id, x: positions[id][0], y: positions[id][1]}))});
    await page.goto(`http://127.0.0.1:${httpPort}/?mission=field`);
    await until("the page connects", () => page.evaluate(() => window.uavmap.state().connected));
    let s = await agrees(page, rpc, "field", positions);
    check(s.destinations === 4, "four destinations drawn");

    positions.d5 = [700, 1300];
    await rpc.call("destinations.add", {mission: "field", destinations: [{id: "d5", x: 700, y: 1300}]});
    s = await agrees(page, rpc, "field", positions);
    check(s.destinations === 5, "the new destination drawn");

    positions.a = [300, 200];
    await rpc.call("uavs.update", {mission: "field", uav: {id: "a", x: 300, y: 200, heading: 1.0}});
    await agrees(page, rpc, "field", positions);

    // The server goes away and comes back: the page reconnects by itself.
    rpc.close();
    server.kill("SIGTERM");
    await new Promise((r) => server.on("exit", r));
    await until("the page notices the server is gone",
                async () => !(await page.evaluate(() => window.uavmap.state().connected)));
    server = await startServer(rpcPort, httpPort, data);
    rpc = new Rpc(rpcPort);
    await rpc.open();
    await until("the page reconnects", () => page.evaluate(() => window.uavmap.state().connected));
    await until("the mission is restored", async () => {
      try { await rpc.call("routes.get", {mission: "field"}); return true; } catch { return false; }
    });
    await rpc.call("destinations.remove", {mission: "field", ids: ["d2"]});
    delete positions.d2;
    s = await agrees(page, rpc, "field", positions);
    check(s.destinations === 4, "the removed destination gone after the restart");

    // The geographic demo (scenarios/zurich.jsonl, in WGS84): replayed
    // through the protocol, drawn in lon/lat where the scenario puts
    // everything, followed change by change; its picture is the README's.
    const geo = {};
    const events = fs.readFileSync(scenario, "utf8").trim().split("\n").map((l) => JSON.parse(l));
    for (const [i, e] of events.entries()) {
      const p = e.params;
      for (const u of p.uavs || []) geo[u.id] = [u.lon, u.lat];
      for (const d of p.destinations || []) geo[d.id] = [d.lon, d.lat];
      if (p.uav) geo[p.uav.id] = [p.uav.lon, p.uav.lat];
      await rpc.call(e.method, {mission: "zurich", ...p});
      if (i === 0) {  // the page opened on the mission once it exists
        await page.goto(`http://127.0.0.1:${httpPort}/?mission=zurich`);
        await until("the page connects", () => page.evaluate(() => window.uavmap.state().connected));
      }
      // Checked along the way and at the end: the page follows every change.
      if (i % 40 === 20 || i === events.length - 1) s = await agrees(page, rpc, "zurich", geo);
    }
    const served = await rpc.call("routes.get", {mission: "zurich"});
    check(served.frame === "wgs84", "the demo answers in WGS84");
    check(s.uavs.length === 5, "the demo's five UAVs drawn");
    await page.screenshot({path: screenshot || path.join(work, "map.png")});
  } finally {
    await browser.close();
    rpc.close();
    server.kill("SIGTERM");
  }
  console.log(`${passes} passed, ${failures} failed`);
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e.stack || String(e));
  console.log(`${passes} passed, ${failures + 1} failed`);
  process.exit(1);
});
