// Reads the data blocks that src/report/report_html.cpp embeds in report.html:
//   <script type="application/json" id="seatsim-summary">  summary.json as written by the run
//   <script type="application/json" id="seatsim-model">    model.json as written by the run
//   <script type="application/json" id="seatsim-channels"> channels.csv, packed per column:
//     {"rows": N, "columns": [{"name": "time_s", "f32": "<base64 of N little-endian float32>"},
//                             {"name": "seat_ea_stroke_m", "const": 0}, ...]}
// A column that is the same in every row is sent as one number ("const") to keep the file small.

export function readJsonBlock(id) {
  const el = document.getElementById(id);
  if (!el) return null;
  return JSON.parse(el.textContent);
}

function decodeFloat32(base64, rows) {
  const bin = atob(base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  if (bytes.length !== rows * 4) {
    throw new Error(`channel data has ${bytes.length} bytes, expected ${rows * 4}`);
  }
  return new Float32Array(bytes.buffer);
}

// Returns {rows, names: [...], col: Map(name -> Array of number|null)}; NaN becomes null so that
// uPlot draws a gap instead of a line through it.
export function decodeChannels(pack) {
  const rows = pack.rows;
  const names = [];
  const col = new Map();
  for (const c of pack.columns) {
    let values;
    if (c.f32 !== undefined) {
      const f = decodeFloat32(c.f32, rows);
      values = new Array(rows);
      for (let i = 0; i < rows; ++i) values[i] = Number.isFinite(f[i]) ? f[i] : null;
    } else {
      const v = typeof c.const === 'number' && Number.isFinite(c.const) ? c.const : null;
      values = new Array(rows).fill(v);
    }
    names.push(c.name);
    col.set(c.name, values);
  }
  return { rows, names, col };
}

// Channel-name suffixes and the units they stand for (longest first so that `_m_s2` wins over
// `_m_s` and `_s`, and `_N_m` over `_m`). The list is the one the run's channels.csv uses.
const kUnitSuffixes = [
  ['_m_s2', 'm/s²'], ['_rad_s', 'rad/s'], ['_m_s', 'm/s'], ['_N_m', 'N·m'], ['_deg', 'deg'],
  ['_rad', 'rad'], ['_g', 'g'], ['_N', 'N'], ['_m', 'm'], ['_s', 's'], ['_J', 'J'], ['_1', '1'],
];

export function unitOf(name) {
  for (const [suffix, unit] of kUnitSuffixes) {
    if (name.endsWith(suffix)) return { suffix, unit };
  }
  return { suffix: '', unit: '' };
}

// The name without its unit suffix, e.g. "head_ax_g" -> "head_ax".
export function baseName(name) {
  const { suffix } = unitOf(name);
  return suffix ? name.slice(0, -suffix.length) : name;
}

// Number formatting used everywhere in the page: four significant figures, integers and
// values of 1000 and more without decimals.
export function formatNumber(v) {
  if (v === null || v === undefined || typeof v !== 'number' || !Number.isFinite(v)) return '—';
  if (Number.isInteger(v) && Math.abs(v) < 1e15) return String(v);
  const a = Math.abs(v);
  if (a >= 1000 && a < 1e15) return v.toFixed(0);
  if (a !== 0 && a < 1e-3) return v.toExponential(3);
  return String(Number(v.toPrecision(4)));
}
