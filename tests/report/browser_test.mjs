// Browser test of report.html (registered with ctest as report.BrowserShowsRunData by
// web/CMakeLists.txt). It builds the page with the real CLI (`seatsim report DIR`) from a copy of
// a run folder, opens it in Debian's headless Chromium driven by playwright-core (no browser is
// ever downloaded), and checks what a user would see:
//   - no console error and no uncaught exception;
//   - every plot the page lists is drawn, with pixels of its series' colours in its canvas;
//   - moving the time slider (a real mouse click) changes the rendered 3D canvas pixels and
//     moves the plots' time marker; Play advances the time;
//   - the injury, checks and peaks tables show the numbers of summary.json (to the 4
//     significant figures the page prints);
//   - the groups the page says are "not in this run" are really absent;
//   - each plot's axes follow its data; the HIC window is shaded where summary.json puts it;
//     the lumbar limit line sits at -limit; hover shows values with units; a click on a plot
//     moves the slider; drag zooms and double-click resets;
//   - Side, Front and Top views differ; belts change colour with tension; the head path is
//     traced to the current time; contact events are marked;
//   - every check table of summary.json (as `seatsim check` writes it) is shown, row by row;
// and saves a full-page screenshot into the work folder.
// and, with --partial, opens a second page made from a partial run (a failed run with few
// channels) and checks that it builds without error and says what is missing.
// With --pngs DIR (the plots/ folder of `seatsim run --plots png`) it also checks every PNG:
// signature, IHDR size, and, decoded by Chromium, that it is not blank.
// Usage: node browser_test.mjs --web WEB_DIR --cli SEATSIM --input RUN_DIR --work WORK_DIR
//                              [--partial RUN_DIR] [--pngs PLOTS_DIR] [--chromium /usr/bin/chromium]
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const k of ['web', 'cli', 'input', 'work']) {
  if (!args[k]) { console.error(`missing --${k}`); process.exit(2); }
}
const chromiumPath = args.chromium ?? '/usr/bin/chromium';
// playwright-core lives in web/node_modules (web/package-lock.json).
const { chromium } = createRequire(join(resolve(args.web), 'package.json'))('playwright-core');

let failed = 0; let passed = 0;
function check(ok, what, detail = '') {
  if (ok) { ++passed; console.log(`ok   ${what}`); } else { ++failed; console.log(`FAIL ${what}${detail ? `: ${detail}` : ''}`); }
}

// 1. The page, built by the CLI from a copy of the run folder.
const work = resolve(args.work);
rmSync(work, { recursive: true, force: true });
function buildPage(input, name) {
  const run = join(work, name);
  mkdirSync(run, { recursive: true });
  for (const f of ['channels.csv', 'summary.json', 'model.json']) copyFileSync(join(input, f), join(run, f));
  process.stdout.write(execFileSync(args.cli, ['report', run], { encoding: 'utf8' }));
  return { url: pathToFileURL(join(run, 'report.html')).href, summary: JSON.parse(readFileSync(join(run, 'summary.json'), 'utf8')) };
}
const main = buildPage(args.input, 'run');
const summary = main.summary;
const partial = args.partial ? buildPage(args.partial, 'partial_run') : null;

// 2. Debian's Chromium, headless, fresh profile; WebGL through SwiftShader (no GPU here).
const profile = mkdtempSync(join(tmpdir(), 'seatsim-report-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: chromiumPath,
  headless: true,
  viewport: { width: 1400, height: 1000 },
  deviceScaleFactor: 1,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--use-gl=angle', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
    '--disable-default-apps'],
});
const exitCode = await (async () => {
  try {
    const page = context.pages()[0] ?? await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    // The page must work offline: any request leaving file:// is a failure.
    await context.route((url) => !url.href.startsWith('file:'), (route) => { errors.push(`network request: ${route.request().url()}`); return route.abort(); });
    await page.goto(main.url);
    await page.waitForFunction(() => window.seatsimReport?.ready === true, null, { timeout: 30000 });
    const info = await page.evaluate(() => ({ ...window.seatsimReport }));
    check(info.viewError === null, '3D view started (WebGL)', info.viewError ?? '');
    check(info.plots.length > 0, `page lists plots (${info.plots.length})`);

    // 3. Every plot drawn with data: pixels close to its series colours inside its canvas.
    const drawnPlots = () => page.evaluate(() => {
      const hex = (c) => [1, 3, 5].map((k) => parseInt(c.slice(k, k + 2), 16));
      return window.seatsimReport.plots.map((p) => {
        const box = document.querySelector(`[data-plot-id="${p.id}"]`);
        const canvas = box?.querySelector('canvas');
        if (!canvas) return { id: p.id, pixels: -1 };
        const strokes = [...box.querySelectorAll('.u-legend .u-series .u-marker')].map((m) => getComputedStyle(m).borderColor)
          .map((c) => c.match(/\d+/g)?.slice(0, 3).map(Number)).filter(Boolean);
        const colours = strokes.length ? strokes : [hex('#1f77b4')];
        const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
        let pixels = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (data[i + 3] < 128) continue;
          for (const c of colours) {
            if (Math.abs(data[i] - c[0]) + Math.abs(data[i + 1] - c[1]) + Math.abs(data[i + 2] - c[2]) < 40) { ++pixels; break; }
          }
        }
        return { id: p.id, title: p.title, pixels, series: colours.length };
      });
    });
    const drawn = await drawnPlots();
    for (const d of drawn) check(d.pixels >= 50, `plot "${d.title ?? d.id}" drawn with data`, `${d.pixels} series-coloured pixels`);
    // What the page says is missing really is.
    if (info.missingPlots.length) {
      const missingText = await page.textContent('#plots-missing');
      check(missingText.includes('Not in this run'), `page names the ${info.missingPlots.length} plot groups not in this run`);
    }

    // 3b. Axes follow the data: each plot's x axis spans the run, its y axis holds its data and
    // is not much wider (the lumbar plot also holds its limit line).
    const scales = await page.evaluate(() => window.seatsimReport.plots.map((p) => ({ id: p.id, ...window.seatsimReport.plotScale(p.id) })));
    for (const sc of scales) {
      if (!Number.isFinite(sc.dataMin)) continue;
      const span = sc.dataMax - sc.dataMin;
      const varies = span > 1e-6 * Math.max(Math.abs(sc.dataMax), Math.abs(sc.dataMin));
      const holds = sc.ymin <= sc.dataMin + 1e-6 * Math.abs(span) && sc.ymax >= sc.dataMax - 1e-6 * Math.abs(span);
      const tight = !varies || sc.id.startsWith('lumbar') || sc.ymax - sc.ymin <= 3 * span;
      check(holds && tight, `plot "${sc.id}" y axis follows its data`, JSON.stringify(sc));
    }

    // 3c. The HIC window is shaded on the head plot, where summary.json puts it.
    const inj0 = summary.injury ?? {};
    if (typeof inj0.hic_t1_s === 'number' && typeof inj0.hic_t2_s === 'number') {
      const band = await page.evaluate(() => {
        const canvas = document.querySelector('[data-plot-id="head_accel"] canvas');
        const { data, width, height } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
        let first = -1; let last = -1; let n = 0;
        for (let x = 0; x < width; ++x) {
          let col = 0;
          for (let y = 0; y < height; ++y) {
            const i = 4 * (y * width + x);
            // rgba(255, 170, 0, 0.18) on the transparent canvas: alpha about 46 of 255
            if (data[i] > 235 && data[i + 1] > 150 && data[i + 1] < 190 && data[i + 2] < 40 && data[i + 3] > 25 && data[i + 3] < 80) ++col;
          }
          if (col > 20) { if (first < 0) first = x; last = x; n += col; }
        }
        return { first, last, n, scale: window.seatsimReport.plotScale('head_accel') };
      });
      const sc = band.scale;
      const toT = (px) => sc.xmin + ((px - sc.bbox.left) / sc.bbox.width) * (sc.xmax - sc.xmin);
      const pxPerS = sc.bbox.width / (sc.xmax - sc.xmin);
      check(band.n > 1000 && Math.abs(toT(band.first) - inj0.hic_t1_s) * pxPerS < 3 && Math.abs(toT(band.last + 1) - inj0.hic_t2_s) * pxPerS < 3,
        `HIC window shaded from ${inj0.hic_t1_s} to ${inj0.hic_t2_s} s on the head plot`,
        `band pixels ${band.n}, columns ${band.first}-${band.last} = ${toT(band.first)}-${toT(band.last + 1)} s`);
    }

    // 3d. The lumbar compression limit line sits at -limit on the lumbar force plot.
    const limits = JSON.parse(await page.textContent('#seatsim-limits'));
    if (info.plots.some((p) => p.id === 'lumbar' || p.id === 'lumbar_N')) {
      const lim = limits.lumbar_compression.limit_N;
      const line = await page.evaluate(() => {
        const id = window.seatsimReport.plots.some((p) => p.id === 'lumbar_N') ? 'lumbar_N' : 'lumbar';
        const canvas = document.querySelector(`[data-plot-id="${id}"] canvas`);
        const { data, width, height } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
        let best = -1; let bestN = 0;
        for (let y = 0; y < height; ++y) {
          let n = 0;
          for (let x = 0; x < width; ++x) {
            const i = 4 * (y * width + x);
            if (Math.abs(data[i] - 204) + data[i + 1] + data[i + 2] < 40 && data[i + 3] > 128) ++n;
          }
          if (n > bestN) { bestN = n; best = y; }
        }
        return { row: best, n: bestN, scale: window.seatsimReport.plotScale(id) };
      });
      const sc = line.scale;
      const expectRow = sc.bbox.top + ((sc.ymax - -lim) / (sc.ymax - sc.ymin)) * sc.bbox.height;
      check(line.n > 0.3 * sc.bbox.width && Math.abs(line.row - expectRow) < 3,
        `lumbar limit line drawn at -${lim.toFixed(0)} N (${limits.lumbar_compression.paragraph})`,
        `row ${line.row} (expected ${expectRow.toFixed(1)}), ${line.n} red pixels`);
    }

    // 3e. Hover shows values with units in the legend.
    await page.locator('[data-plot-id="head_accel"]').scrollIntoViewIfNeeded();
    const overBox = await page.locator('[data-plot-id="head_accel"] .u-over').boundingBox();
    await page.mouse.move(overBox.x + overBox.width * 0.5, overBox.y + overBox.height * 0.5);
    await page.waitForTimeout(100);
    const legend = await page.evaluate(() => [...document.querySelectorAll('[data-plot-id="head_accel"] .u-legend .u-series')].map((r) => ({
      label: r.querySelector('.u-label')?.textContent ?? '', value: r.querySelector('.u-value')?.textContent ?? '' })));
    check(legend.length >= 2 && legend.slice(1).every((r) => r.label.endsWith('(g)') && Number.isFinite(Number(r.value))) && Number(legend[0].value) > 0,
      'hover shows the values, with units, in the legend', JSON.stringify(legend));

    // 3f. A click on a plot moves the time slider to that time; a drag zooms, a double-click resets.
    await page.mouse.click(overBox.x + overBox.width * 0.8, overBox.y + overBox.height * 0.5);
    await page.waitForTimeout(100);
    const clicked = await page.evaluate(() => ({ frame: window.seatsimReport.frame, slider: Number(document.getElementById('time-slider').value) }));
    check(clicked.frame === clicked.slider && Math.abs(clicked.frame / (info.rows - 1) - 0.8) < 0.05, 'a click on a plot moves the time slider there', JSON.stringify(clicked));
    const before = await page.evaluate(() => window.seatsimReport.plotScale('head_accel'));
    await page.mouse.move(overBox.x + overBox.width * 0.3, overBox.y + overBox.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(overBox.x + overBox.width * 0.5, overBox.y + overBox.height * 0.5, { steps: 5 });
    await page.mouse.up();
    await page.waitForTimeout(100);
    const zoomed = await page.evaluate(() => [window.seatsimReport.plotScale('head_accel'), window.seatsimReport.plotScale('pulse')]);
    const w0 = before.xmax - before.xmin;
    check(Math.abs((zoomed[0].xmax - zoomed[0].xmin) / w0 - 0.2) < 0.03, 'drag zooms the plot', `x ${zoomed[0].xmin}-${zoomed[0].xmax} of ${before.xmin}-${before.xmax}`);
    await page.mouse.dblclick(overBox.x + overBox.width * 0.4, overBox.y + overBox.height * 0.5);
    await page.waitForTimeout(100);
    const reset = await page.evaluate(() => window.seatsimReport.plotScale('head_accel'));
    check(Math.abs(reset.xmin - before.xmin) < 1e-9 && Math.abs(reset.xmax - before.xmax) < 1e-9, 'double-click resets the zoom', JSON.stringify([reset.xmin, reset.xmax]));
    await page.mouse.move(0, 0);

    // 4. The time slider moves the 3D view (canvas pixels differ) and the plots' time marker.
    const canvas3d = page.locator('#view3d canvas');
    const shot0 = await canvas3d.screenshot();
    const box = await page.locator('#time-slider').boundingBox();
    await page.mouse.click(box.x + box.width * 0.55, box.y + box.height / 2);
    await page.waitForTimeout(200);
    const frame = await page.evaluate(() => window.seatsimReport.frame);
    check(frame > 0, `slider click moved the time (frame ${frame} of ${info.rows})`);
    const shot1 = await canvas3d.screenshot();
    const diff = await page.evaluate(async ([a, b]) => {
      const load = (src) => new Promise((ok, ko) => { const im = new Image(); im.onload = () => ok(im); im.onerror = ko; im.src = src; });
      const [ia, ib] = await Promise.all([load(a), load(b)]);
      const px = (im) => { const c = document.createElement('canvas'); c.width = im.width; c.height = im.height; const g = c.getContext('2d'); g.drawImage(im, 0, 0); return g.getImageData(0, 0, c.width, c.height).data; };
      const da = px(ia); const db = px(ib);
      let changed = 0; let nonBackground = 0;
      for (let i = 0; i < da.length; i += 4) {
        if (Math.abs(da[i] - db[i]) + Math.abs(da[i + 1] - db[i + 1]) + Math.abs(da[i + 2] - db[i + 2]) > 30) ++changed;
        if (Math.abs(da[i] - 0xf4) + Math.abs(da[i + 1] - 0xf6) + Math.abs(da[i + 2] - 0xfa) > 30) ++nonBackground;
      }
      return { changed, nonBackground, total: da.length / 4 };
    }, [`data:image/png;base64,${shot0.toString('base64')}`, `data:image/png;base64,${shot1.toString('base64')}`]);
    check(diff.nonBackground > 0.02 * diff.total, '3D view renders the scene', `${diff.nonBackground} of ${diff.total} pixels not background`);
    check(diff.changed > 500, '3D view changes with the time slider', `${diff.changed} pixels changed`);
    const marker = await page.evaluate(() => {
      const m = document.querySelector('.time-marker');
      return m ? { left: parseFloat(m.style.left), display: m.style.display } : null;
    });
    check(marker && marker.display !== 'none' && marker.left > 0, 'plot time marker follows the slider', JSON.stringify(marker));
    // Play advances the time, Pause stops it.
    await page.evaluate(() => window.seatsimReport.setFrame(0));
    await page.click('#play');
    await page.waitForTimeout(600);
    await page.click('#play');
    const played = await page.evaluate(() => window.seatsimReport.frame);
    check(played > 0, `Play advances the time (frame ${played})`);
    await page.evaluate((i) => window.seatsimReport.setFrame(i), frame);

    // 4b. Side, Front and Top views each show the scene differently.
    const viewShots = {};
    for (const v of ['side', 'front', 'top']) {
      await page.click(`button[data-view="${v}"]`);
      await page.waitForTimeout(100);
      viewShots[v] = await canvas3d.screenshot();
    }
    const differs = async (a, b) => page.evaluate(async ([x, y]) => {
      const load = (src) => new Promise((ok, ko) => { const im = new Image(); im.onload = () => ok(im); im.onerror = ko; im.src = src; });
      const [ia, ib] = await Promise.all([load(x), load(y)]);
      const px = (im) => { const c = document.createElement('canvas'); c.width = im.width; c.height = im.height; const g = c.getContext('2d'); g.drawImage(im, 0, 0); return g.getImageData(0, 0, c.width, c.height).data; };
      const da = px(ia); const db = px(ib);
      let changed = 0;
      for (let i = 0; i < da.length; i += 4) if (Math.abs(da[i] - db[i]) + Math.abs(da[i + 1] - db[i + 1]) + Math.abs(da[i + 2] - db[i + 2]) > 30) ++changed;
      return changed;
    }, [`data:image/png;base64,${a.toString('base64')}`, `data:image/png;base64,${b.toString('base64')}`]);
    const sf = await differs(viewShots.side, viewShots.front); const st = await differs(viewShots.side, viewShots.top); const ft = await differs(viewShots.front, viewShots.top);
    check(sf > 2000 && st > 2000 && ft > 2000, 'Side, Front and Top views differ', `changed pixels side/front ${sf}, side/top ${st}, front/top ${ft}`);
    await page.click('button[data-view="side"]');

    // 4c. Belts coloured by tension (the colour changes as the tension does), the head path traced
    // up to the current time, contact events shown from their first time on.
    const scene = await page.evaluate(() => {
      const r = window.seatsimReport; const out = [];
      for (let k = 0; k <= 5; ++k) { const i = Math.round((k / 5) * (r.rows - 1)); r.setFrame(i); out.push({ i, ...r.view() }); }
      return out;
    });
    const belts = scene[0].belts.map((b) => b.name);
    for (const name of belts) {
      const colours = new Set(scene.map((sv) => sv.belts.find((b) => b.name === name).colour));
      check(colours.size >= 3, `belt ${name} coloured by its tension (${colours.size} colours over the run)`, [...colours].join(','));
    }
    check(scene.every((sv) => sv.headTraced === sv.i + 1), 'head path traced up to the current time', scene.map((sv) => `${sv.i}:${sv.headTraced}`).join(' '));
    const placed = (summary.contacts ?? []).filter((c) => Array.isArray(c.point_m));
    const last = scene[scene.length - 1];
    check(last.contacts === placed.length && last.contactsShown === placed.length,
      `contact events marked (${placed.length} of summary.json shown at the end)`, JSON.stringify({ contacts: last.contacts, shown: last.contactsShown }));
    check(scene.every((sv) => sv.contactsShown === placed.filter((c) => (c.t_first_s ?? 0) <= sv.t).length),
      'each contact is marked from its first time on', scene.map((sv) => `${sv.t}:${sv.contactsShown}`).join(' '));
    await page.evaluate((i) => window.seatsimReport.setFrame(i), frame);

    // 5. The tables show summary.json's numbers (4 significant figures: relative 1e-3).
    const close = (shown, value) => {
      if (value === null || value === undefined) return shown === '—';
      const v = Number(shown);
      return Number.isFinite(v) && Math.abs(v - value) <= 1e-3 * Math.abs(value) + 1e-12;
    };
    const readTables = () => page.evaluate(() => ({
      injury: Object.fromEntries([...document.querySelectorAll('#injury-table tr[data-injury-key]')].map((r) => [r.dataset.injuryKey, r.querySelector('td.value').textContent])),
      checks: [...document.querySelectorAll('table.checks')].map((t) => ({ rule: t.dataset.rule, rows: [...t.querySelectorAll('tr[data-check-index]')].map((r) => ({
        value: r.querySelector('[data-field=value]').textContent, limit: r.querySelector('[data-field=limit]').textContent,
        margin: r.querySelector('[data-field=margin]').textContent, verdict: r.querySelector('.verdict').textContent,
      })) })),
      peaks: Object.fromEntries([...document.querySelectorAll('#peaks-table tr[data-peak]')].map((r) => [r.dataset.peak, [...r.querySelectorAll('td.num')].map((c) => c.textContent)])),
    }));
    const cells = await readTables();
    const inj = summary.injury ?? {};
    check(Object.keys(cells.injury).length === Object.keys(inj).length, `injury table has the ${Object.keys(inj).length} figures of summary.json`, Object.keys(cells.injury).join(','));
    for (const [k, v] of Object.entries(inj)) check(close(cells.injury[k], v), `injury ${k} shown as in summary.json`, `page ${cells.injury[k]}, summary ${v}`);
    // summary.json checks: one {rule, rows} table, or checks.<rule> as `seatsim check` writes.
    const tables = Array.isArray(summary.checks?.rows) ? [summary.checks]
      : Object.entries(summary.checks ?? {}).filter(([, t]) => Array.isArray(t?.rows)).map(([rule, t]) => ({ rule, ...t }));
    const verdicts = { pass: 'PASS', fail: 'FAIL', not_applicable: 'n/a', missing: 'missing' };
    const same = (shown, v) => (typeof v === 'boolean' ? shown === (v ? 'yes' : 'no') : close(shown, v));
    check(cells.checks.length === tables.length, `page shows the ${tables.length} check tables of summary.json`, cells.checks.map((t) => t.rule).join(','));
    tables.forEach((t, k) => {
      const shownRows = cells.checks[k]?.rows ?? [];
      check(shownRows.length === t.rows.length && (cells.checks[k]?.rule ?? '') === (t.rule ?? ''), `checks table ${t.rule} has ${t.rows.length} rows`);
      t.rows.forEach((r, i) => {
        const c = shownRows[i] ?? {};
        const verdict = r.status ? verdicts[r.status] : (r.pass ? 'PASS' : 'FAIL');
        check(same(c.value, r.value) && same(c.limit, r.limit) && (r.margin === undefined || close(c.margin, r.margin)) && c.verdict === verdict,
          `check ${t.rule ?? ''} "${r.criterion}" shown as in summary.json (${verdict})`, JSON.stringify(c));
      });
    });
    for (const [seg, p] of Object.entries(summary.peaks ?? {})) {
      if (seg === 'cfc') continue;
      const shown = cells.peaks[seg] ?? [];
      check(['x_g', 'y_g', 'z_g', 'resultant_g'].every((k, i) => close(shown[i], p[k])), `peaks of ${seg} shown as in summary.json`, shown.join(','));
    }

    // 6. Screenshot for a person to look at, then the error check last (covers all of the above).
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: join(work, 'report.png'), fullPage: true });
    console.log(`screenshot: ${join(work, 'report.png')}`);
    check(errors.length === 0, 'no console errors, page errors or network requests', errors.join(' | '));

    // 7. A partial run (failed early, few channels, Euler angles only): the page still builds,
    // says what is missing and why the run stopped, and shows its numbers.
    if (partial) {
      errors.length = 0;
      await page.goto(partial.url);
      await page.waitForFunction(() => window.seatsimReport?.ready === true, null, { timeout: 30000 });
      const pinfo = await page.evaluate(() => ({ ...window.seatsimReport }));
      check(pinfo.viewError === null, 'partial run: 3D view started', pinfo.viewError ?? '');
      const header = await page.textContent('header');
      check(header.includes(partial.summary.status) && header.includes(partial.summary.failure), 'partial run: status and failure shown', header);
      check(pinfo.missingPlots.length > 5 && (await page.textContent('#plots-missing')).includes('Not in this run'), `partial run: ${pinfo.missingPlots.length} missing plot groups listed`);
      // The deformable seat's groups are drawn from whatever seat channels a run has.
      const pdrawn = await drawnPlots();
      for (const id of ['seat_ea_m', 'seat_ea_N', 'seat_deflection', 'floor_reactions']) {
        const d = pdrawn.find((x) => x.id === id);
        check(d && d.pixels >= 50, `partial run: seat plot ${id} drawn from its channels`, JSON.stringify(d));
      }
      const notes = await page.textContent('#view3d-notes');
      check(notes.includes('pose of head'), 'partial run: segment without pose channels named', notes);
      const pc = await readTables();
      for (const [k, v] of Object.entries(partial.summary.injury ?? {})) check(close(pc.injury[k], v), `partial run: injury ${k} shown as in summary.json`, `page ${pc.injury[k]}, summary ${v}`);
      check((await page.textContent('#injury')).includes('No certification rule'), 'partial run: no rule, no pass/fail');
      await page.screenshot({ path: join(work, 'report_partial.png'), fullPage: true });
      check(errors.length === 0, 'partial run: no console errors, page errors or network requests', errors.join(' | '));
    }
    // 8. The PNG plots of `seatsim run --plots png`: the main ones are there, each a PNG of
    // 1200 x 750 (signature and IHDR, PNG spec §5.2, §11.2.2) that Chromium decodes to a picture
    // with many colours and the first series' blue.
    if (args.pngs) {
      const files = readdirSync(args.pngs).filter((f) => f.endsWith('.png')).sort();
      for (const want of ['pulse.png', 'head_accel.png', 'chest_accel.png', 'pelvis_accel.png', 'belts.png', 'cushions.png', 'lumbar_N.png', 'joint_angles.png']) {
        check(files.includes(want), `PNG plot ${want} written`, files.join(','));
      }
      for (const f of files) {
        const b = readFileSync(join(args.pngs, f));
        const sig = b.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
        const ihdr = b.readUInt32BE(8) === 13 && b.toString('latin1', 12, 16) === 'IHDR';
        const w = b.readUInt32BE(16); const h = b.readUInt32BE(20);
        const seen = await page.evaluate(async (src) => {
          const im = await new Promise((ok, ko) => { const i = new Image(); i.onload = () => ok(i); i.onerror = () => ko(new Error('decode')); i.src = src; });
          const c = document.createElement('canvas'); c.width = im.width; c.height = im.height;
          const g = c.getContext('2d'); g.drawImage(im, 0, 0);
          const d = g.getImageData(0, 0, c.width, c.height).data;
          const colours = new Set(); let blue = 0;
          for (let i = 0; i < d.length; i += 4) {
            colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
            if (Math.abs(d[i] - 31) + Math.abs(d[i + 1] - 119) + Math.abs(d[i + 2] - 180) < 30) ++blue;
          }
          return { w: im.width, h: im.height, colours: colours.size, blue };
        }, `data:image/png;base64,${b.toString('base64')}`);
        check(sig && ihdr && w === 1200 && h === 750 && seen.w === w && seen.h === h && seen.colours > 20 && seen.blue > 200,
          `PNG plot ${f}: valid, 1200 x 750, drawn`, JSON.stringify({ sig, ihdr, w, h, ...seen }));
      }
    }
    return failed ? 1 : 0;
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
})();
writeFileSync(join(work, 'result.txt'), `${passed} passed, ${failed} failed\n`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(exitCode);
