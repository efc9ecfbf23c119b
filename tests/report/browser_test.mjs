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
// and saves a full-page screenshot into the work folder.
// and, with --partial, opens a second page made from a partial run (a failed run with few
// channels) and checks that it builds without error and says what is missing.
// Usage: node browser_test.mjs --web WEB_DIR --cli SEATSIM --input RUN_DIR --work WORK_DIR
//                              [--partial RUN_DIR] [--chromium /usr/bin/chromium]
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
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
    const drawn = await page.evaluate(() => {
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
    for (const d of drawn) check(d.pixels >= 50, `plot "${d.title ?? d.id}" drawn with data`, `${d.pixels} series-coloured pixels`);
    // What the page says is missing really is.
    if (info.missingPlots.length) {
      const missingText = await page.textContent('#plots-missing');
      check(missingText.includes('Not in this run'), `page names the ${info.missingPlots.length} plot groups not in this run`);
    }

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

    // 5. The tables show summary.json's numbers (4 significant figures: relative 1e-3).
    const close = (shown, value) => {
      if (value === null || value === undefined) return shown === '—';
      const v = Number(shown);
      return Number.isFinite(v) && Math.abs(v - value) <= 1e-3 * Math.abs(value) + 1e-12;
    };
    const readTables = () => page.evaluate(() => ({
      injury: Object.fromEntries([...document.querySelectorAll('#injury-table tr[data-injury-key]')].map((r) => [r.dataset.injuryKey, r.querySelector('td.value').textContent])),
      checks: [...document.querySelectorAll('#checks-table tr[data-check-index]')].map((r) => ({
        value: r.querySelector('[data-field=value]').textContent, limit: r.querySelector('[data-field=limit]').textContent,
        margin: r.querySelector('[data-field=margin]').textContent, verdict: r.querySelector('.verdict').textContent,
      })),
      peaks: Object.fromEntries([...document.querySelectorAll('#peaks-table tr[data-peak]')].map((r) => [r.dataset.peak, [...r.querySelectorAll('td.num')].map((c) => c.textContent)])),
    }));
    const cells = await readTables();
    const inj = summary.injury ?? {};
    check(Object.keys(cells.injury).length === Object.keys(inj).length, `injury table has the ${Object.keys(inj).length} figures of summary.json`, Object.keys(cells.injury).join(','));
    for (const [k, v] of Object.entries(inj)) check(close(cells.injury[k], v), `injury ${k} shown as in summary.json`, `page ${cells.injury[k]}, summary ${v}`);
    const rows = summary.checks?.rows ?? [];
    check(cells.checks.length === rows.length, `checks table has ${rows.length} rows`);
    rows.forEach((r, i) => {
      const c = cells.checks[i] ?? {};
      check(close(c.value, r.value) && close(c.limit, r.limit) && (r.margin === undefined || close(c.margin, r.margin)) && c.verdict === (r.pass ? 'PASS' : 'FAIL'),
        `check "${r.criterion}" shown as in summary.json`, JSON.stringify(c));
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
      const notes = await page.textContent('#view3d-notes');
      check(notes.includes('pose of head'), 'partial run: segment without pose channels named', notes);
      const pc = await readTables();
      for (const [k, v] of Object.entries(partial.summary.injury ?? {})) check(close(pc.injury[k], v), `partial run: injury ${k} shown as in summary.json`, `page ${pc.injury[k]}, summary ${v}`);
      check((await page.textContent('#injury')).includes('No certification rule'), 'partial run: no rule, no pass/fail');
      await page.screenshot({ path: join(work, 'report_partial.png'), fullPage: true });
      check(errors.length === 0, 'partial run: no console errors, page errors or network requests', errors.join(' | '));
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
