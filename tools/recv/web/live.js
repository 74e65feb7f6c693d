// The live page: one EventSource on /events; each message is an update from driftless-recv's
// feed (tools/recv/src/live_feed.hpp): new points to append, and the current state.
"use strict";

// What a test (or a curious user in the console) can read: how many updates were drawn.
const live = { updates: 0, lastUpdateMs: null, epoch: null, state: null, connected: false,
               points: { rates: 0, biases: 0 } };
window.driftlessLive = live;

const RATE_POINTS = 7500;  // as the feed keeps: 300 s at 25 points per second
const BIAS_POINTS = 7200;  // one hour at 2 points per second
const AXIS_COLORS = ["#d62728", "#2ca02c", "#1f77b4"];
const BAND_COLORS = ["rgba(214,39,40,0.12)", "rgba(44,160,44,0.12)", "rgba(31,119,180,0.12)"];

function emptyColumns(n) { return Array.from({ length: n }, () => []); }

const store = {
  rates: { t: [], gyro: emptyColumns(3), accel: emptyColumns(3), servo: emptyColumns(2) },
  biases: { t: [], gyroBias: emptyColumns(6), gyroSigma: emptyColumns(6), accelBias: emptyColumns(6),
            accelSigma: emptyColumns(6) },
};

function clearStore() {
  for (const group of Object.values(store)) {
    for (const [key, value] of Object.entries(group)) group[key] = key === "t" ? [] : emptyColumns(value.length);
  }
}

function append(target, source, cap) {
  for (const v of source) target.push(v);
  if (target.length > cap) target.splice(0, target.length - cap);
}

function chartWidth(el) { return Math.max(320, el.clientWidth - 10); }

function lineChart(id, title, unit, labels, colors) {
  const el = document.getElementById(id);
  const series = [{ label: "t, s" }];
  labels.forEach((label, i) => series.push({ label, stroke: colors[i], width: 1.5, value: (u, v) => v == null ? "–" : v.toFixed(3) }));
  const opts = {
    title, width: chartWidth(el), height: 260,
    scales: { x: { time: false } },
    axes: [{ label: "unit time, s" }, { label: unit, size: 70 }],
    series,
  };
  return new uPlot(opts, [[], ...labels.map(() => [])], el);
}

// The y range of a bias chart: from the first point whose every σ is within twice the latest σ
// (the filter has converged), since the turn-on prior is a thousand times wider than what
// follows and would flatten everything after it. Before that point exists, all of it.
function settledRange(u) {
  const [t, e1, e2, e3, u1, l1, u2, l2, u3, l3] = u.data;
  const n = t.length;
  if (n === 0) return [-1, 1];
  const width = (k) => Math.max(u1[k] - l1[k], u2[k] - l2[k], u3[k] - l3[k]);
  const latest = width(n - 1);
  let from = 0;
  while (from < n - 1 && !(width(from) <= 2 * latest)) ++from;
  let lo = Infinity;
  let hi = -Infinity;
  for (const column of [e1, e2, e3, u1, l1, u2, l2, u3, l3]) {
    for (let k = from; k < n; ++k) {
      const v = column[k];
      if (v == null) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [-1, 1];  // nothing but gaps yet
  if (!(hi > lo)) return [lo - 1, lo + 1];
  const margin = 0.05 * (hi - lo);
  return [lo - margin, hi + margin];
}

// Three estimates and, behind each, its ±1σ band (two hidden edge series per axis).
function biasChart(id, title, unit) {
  const el = document.getElementById(id);
  const series = [{ label: "t, s" }];
  ["x", "y", "z"].forEach((axis, i) => series.push({ label: axis, stroke: AXIS_COLORS[i], width: 1.5,
    value: (u, v) => v == null ? "–" : v.toFixed(2) }));
  const bands = [];
  ["x", "y", "z"].forEach((axis, i) => {
    const upper = series.length;
    series.push({ label: axis + " +σ", stroke: "transparent", width: 0, points: { show: false } });
    series.push({ label: axis + " −σ", stroke: "transparent", width: 0, points: { show: false } });
    bands.push({ series: [upper, upper + 1], fill: BAND_COLORS[i] });
  });
  const opts = {
    title, width: chartWidth(el), height: 260,
    scales: { x: { time: false }, y: { range: settledRange } },
    axes: [{ label: "unit time, s" }, { label: unit, size: 70 }],
    series, bands,
  };
  const chart = new uPlot(opts, [[], [], [], [], [], [], [], [], [], []], el);
  chart.latest = document.createElement("div");
  chart.latest.className = "latest";
  el.appendChild(chart.latest);
  return chart;
}

const charts = {
  gyro: lineChart("chart-gyro", "Corrected angular rate", "°/s", ["x", "y", "z"], AXIS_COLORS),
  accel: lineChart("chart-accel", "Corrected specific force", "m/s²", ["x", "y", "z"], AXIS_COLORS),
  servo: lineChart("chart-servo", "Servo commands (the rotation schedule)", "°", ["servo 1", "servo 2"],
                   ["#9467bd", "#ff7f0e"]),
  gyroBias1: biasChart("chart-gyro-bias-1", "Gyro bias, sensor 1 (in S₁): change from the latest, ±1σ", "°/h"),
  gyroBias2: biasChart("chart-gyro-bias-2", "Gyro bias, sensor 2 (in S₂): change from the latest, ±1σ", "°/h"),
  accelBias1: biasChart("chart-accel-bias-1", "Accelerometer bias, sensor 1 (in S₁): change from the latest, ±1σ", "mg"),
  accelBias2: biasChart("chart-accel-bias-2", "Accelerometer bias, sensor 2 (in S₂): change from the latest, ±1σ", "mg"),
};

function latestOf(column) {
  for (let k = column.length - 1; k >= 0; --k) if (column[k] != null) return column[k];
  return null;
}

// Each estimate drawn as its change from its latest value: a sensor's three biases can lie tens of
// thousands of °/h apart, and on one shared axis their wander and σ would be invisible. The
// latest values themselves are written under the chart.
function biasData(estimates, sigmas, sensor) {
  const out = [store.biases.t];
  const change = [];
  for (let a = 0; a < 3; ++a) {
    const b = estimates[3 * sensor + a];
    const now = latestOf(b);
    change.push(b.map((v) => v == null || now == null ? null : v - now));
  }
  out.push(...change);
  for (let a = 0; a < 3; ++a) {
    const s = sigmas[3 * sensor + a];
    out.push(change[a].map((v, k) => v == null || s[k] == null ? null : v + s[k]));
    out.push(change[a].map((v, k) => v == null || s[k] == null ? null : v - s[k]));
  }
  return out;
}

function showLatest(chart, estimates, sigmas, sensor, unit, digits) {
  const parts = ["x", "y", "z"].map((axis, a) => {
    const b = latestOf(estimates[3 * sensor + a]);
    const s = latestOf(sigmas[3 * sensor + a]);
    return b == null ? axis + " –" : `${axis} ${b.toFixed(digits)} ± ${s == null ? "–" : s.toFixed(digits)}`;
  });
  chart.latest.textContent = "latest: " + parts.join(",  ") + " " + unit;
}

function redraw() {
  const r = store.rates;
  charts.gyro.setData([r.t, ...r.gyro]);
  charts.accel.setData([r.t, ...r.accel]);
  charts.servo.setData([r.t, ...r.servo]);
  const b = store.biases;
  charts.gyroBias1.setData(biasData(b.gyroBias, b.gyroSigma, 0));
  charts.gyroBias2.setData(biasData(b.gyroBias, b.gyroSigma, 1));
  charts.accelBias1.setData(biasData(b.accelBias, b.accelSigma, 0));
  charts.accelBias2.setData(biasData(b.accelBias, b.accelSigma, 1));
  showLatest(charts.gyroBias1, b.gyroBias, b.gyroSigma, 0, "°/h", 1);
  showLatest(charts.gyroBias2, b.gyroBias, b.gyroSigma, 1, "°/h", 1);
  showLatest(charts.accelBias1, b.accelBias, b.accelSigma, 0, "mg", 3);
  showLatest(charts.accelBias2, b.accelBias, b.accelSigma, 1, "mg", 3);
}

function setText(id, text, alert) {
  const el = document.getElementById(id);
  el.textContent = text;
  el.classList.toggle("alert", Boolean(alert));
}

function number(v, digits) { return v == null ? "–" : Number(v).toFixed(digits); }
function pair(v) { return v == null ? "–" : v.join(" / "); }
function total(v) { return v == null ? 0 : v.reduce((a, b) => a + b, 0); }

function showState(s) {
  const link = s.link;
  document.getElementById("source").textContent = s.source;
  setText("t_s", s.t_s == null ? "–" : number(s.t_s, 2) + " s");
  setText("flags", s.flags == null ? "–" : s.flags, s.flags != null && s.flags !== "ok");
  setText("schedule", s.schedule_state == null ? "–" :
    s.schedule_state + (s.rotation_enabled ? "" : " (rotation stopped)"), s.rotation_enabled === false);
  setText("calibration", s.calibration == null ? "–" : s.calibration, s.calibration === "uncalibrated");
  setText("sigma", s.largest_gyro_sigma_dph == null ? "–" :
    number(s.largest_gyro_sigma_dph, 1) + " °/h, " + number(s.largest_accel_sigma_mg, 3) + " mg");
  setText("held_out", s.servos_held_out == null ? "–" :
    (s.servos_held_out === 0 ? "none" : ["", "servo 1", "servo 2", "both"][s.servos_held_out & 3]), s.servos_held_out > 0);
  setText("frames_per_s", number(link.frames_per_s, 0));
  setText("frames", link.frames);
  setText("crc_errors", link.crc_errors, link.crc_errors > 0);
  setText("sequence_gaps", link.sequence_gaps, link.sequence_gaps > 0);
  setText("raw_sequence_gaps", link.raw_sequence_gaps, link.raw_sequence_gaps > 0);
  setText("samples_before_first", link.samples_before_first == null ? "–" : link.samples_before_first + " samples");
  setText("degraded", s.degraded_rows + " of " + s.corrected_rows, s.degraded_rows > 0);
  setText("tx_frames_dropped", link.tx_frames_dropped ?? "–", link.tx_frames_dropped > 0);
  setText("pairing_drops", link.pairing_drops ?? "–", link.pairing_drops > 0);
  setText("i2c_errors", pair(link.i2c_errors), total(link.i2c_errors) > 0);
  setText("sensor_resets", pair(link.sensor_resets), total(link.sensor_resets) > 0);
  setText("ended", s.ended == null ? "receiving" : "ended: " + s.ended, s.ended != null);

  const badge = document.getElementById("converged");
  if (s.converged) {
    badge.className = "badge converged";
    badge.textContent = "converged";
  } else if (s.largest_gyro_sigma_dph != null) {
    badge.className = "badge converging";
    badge.textContent = "converging: σ " + number(s.largest_gyro_sigma_dph, 1) + " °/h (≤ " + s.converged_gyro_sigma_dph +
      "), " + number(s.largest_accel_sigma_mg, 2) + " mg (≤ " + s.converged_accel_sigma_mg + ")";
  } else {
    badge.className = "badge waiting";
    badge.textContent = "no bias estimate yet";
  }
  if (s.ended != null && !s.converged) badge.classList.add("ended");
}

let freshConnection = true;

function apply(update) {
  if (freshConnection || update.epoch !== live.epoch) clearStore();
  freshConnection = false;
  live.epoch = update.epoch;
  const r = update.rates;
  append(store.rates.t, r.t_s, RATE_POINTS);
  r.gyro_dps.forEach((c, i) => append(store.rates.gyro[i], c, RATE_POINTS));
  r.accel_mps2.forEach((c, i) => append(store.rates.accel[i], c, RATE_POINTS));
  r.servo_command_deg.forEach((c, i) => append(store.rates.servo[i], c, RATE_POINTS));
  const b = update.biases;
  append(store.biases.t, b.t_s, BIAS_POINTS);
  b.gyro_bias_dph.forEach((c, i) => append(store.biases.gyroBias[i], c, BIAS_POINTS));
  b.gyro_sigma_dph.forEach((c, i) => append(store.biases.gyroSigma[i], c, BIAS_POINTS));
  b.accel_bias_mg.forEach((c, i) => append(store.biases.accelBias[i], c, BIAS_POINTS));
  b.accel_sigma_mg.forEach((c, i) => append(store.biases.accelSigma[i], c, BIAS_POINTS));
  redraw();
  showState(update.state);
  live.state = update.state;
  live.points = { rates: store.rates.t.length, biases: store.biases.t.length };
  live.updates += 1;
  live.lastUpdateMs = Date.now();
}

const events = new EventSource("/events");
events.onopen = () => { freshConnection = true; live.connected = true; };
events.onmessage = (e) => apply(JSON.parse(e.data));
events.onerror = () => {
  live.connected = false;
  const badge = document.getElementById("converged");
  badge.className = "badge lost";
  badge.textContent = "link to driftless-recv lost (retrying)";
};

window.addEventListener("resize", () => {
  for (const chart of Object.values(charts)) chart.setSize({ width: chartWidth(chart.root.parentElement), height: 260 });
});
