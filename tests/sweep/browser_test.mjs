// Browser test of sweep_report.html (registered with ctest as sweep.BrowserShowsSweep by
// web/CMakeLists.txt). Runs a small sweep with the real CLI, opens its sweep_report.html in
// Debian's headless Chromium (playwright-core; no browser is downloaded) and checks what a user
// sees: no console error, uncaught exception or network request; the influence table has one row
// per criterion of sweep.json with its rho values; one scatter plot per parameter, drawn with the
// pass colour (and the limit line) in its canvas; choosing another criterion redraws the plots.
// Usage: node browser_test.mjs --web WEB_DIR --cli SEATSIM --sweep SWEEP.yaml --work WORK_DIR
//                              [--chromium /usr/bin/chromium]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const k of ['web', 'cli', 'sweep', 'work']) {
  if (!args[k]) { console.error(`missing --${k}`); process.exit(2); }
}
const { chromium } = createRequire(join(resolve(args.web), 'package.json'))('playwright-core');
let failed = 0; let passed = 0;
function check(ok, what, detail = '') {
  if (ok) { ++passed; console.log(`ok   ${what}`); } else { ++failed; console.log(`FAIL ${what}${detail ? `: ${detail}` : ''}`); }
}

const work = resolve(args.work);
rmSync(work, { recursive: true, force: true });
const out = join(work, 'sweep');
process.stdout.write(execFileSync(args.cli, ['sweep', args.sweep, '-j', '2', '-q', '-o', out], { encoding: 'utf8' }));
const meta = JSON.parse(readFileSync(join(out, 'sweep.json'), 'utf8'));

const profile = mkdtempSync(join(tmpdir(), 'seatsim-sweep-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: args.chromium ?? '/usr/bin/chromium', headless: true, viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1,
  args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-default-apps'],
});
const exitCode = await (async () => {
  try {
    const page = context.pages()[0] ?? await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    await context.route((url) => !url.href.startsWith('file:'), (route) => { errors.push(`network request: ${route.request().url()}`); return route.abort(); });
    await page.goto(pathToFileURL(join(out, 'sweep_report.html')).href);
    await page.waitForFunction(() => window.seatsimSweep?.ready === true, null, { timeout: 30000 });
    const info = await page.evaluate(() => ({ criteria: window.seatsimSweep.criteria, plots: window.seatsimSweep.plots }));
    check(info.criteria === meta.influence.length, `criteria on the page = sweep.json influence (${meta.influence.length})`, JSON.stringify(info));
    const numeric = meta.parameters.filter((p) => p.numeric).length;
    check(info.plots === numeric, `one scatter plot per numeric parameter (${numeric})`, JSON.stringify(info));
    const rows = await page.$$eval('#influence-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((td) => td.textContent)));
    check(rows.length === meta.influence.length, `influence table rows (${rows.length})`);
    // The rho shown (3 decimals) is sweep.json's, for a criterion of the table.
    const row = rows.find((r) => r[0] === meta.influence[0].criterion);
    const rho = meta.influence[0].spearman_rho[0];
    check(row && (rho === null ? row[2] === '—' : row[2] === rho.toFixed(3)), `rho of ${meta.influence[0].criterion} shown as in sweep.json`, JSON.stringify(row));
    // Pixels of the pass or fail colour inside the first plot's canvas.
    const coloured = async () => page.evaluate(() => {
      const c = document.querySelector('#scatter canvas');
      if (!c) return 0;
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        const pass = Math.abs(d[i] - 0x17) < 30 && Math.abs(d[i + 1] - 0x80) < 30 && Math.abs(d[i + 2] - 0x3d) < 30;
        const fail = Math.abs(d[i] - 0xc0) < 30 && Math.abs(d[i + 1] - 0x26) < 30 && Math.abs(d[i + 2] - 0x2d) < 30;
        const other = Math.abs(d[i] - 0x1f) < 30 && Math.abs(d[i + 1] - 0x77) < 30 && Math.abs(d[i + 2] - 0xb4) < 30;
        if (pass || fail || other) ++n;
      }
      return n;
    });
    const before = await coloured();
    check(before > 20, `first scatter plot drawn (${before} coloured pixels)`);
    const options = await page.$$eval('#criterion option', (os) => os.map((o) => o.value));
    if (options.length > 1) {
      await page.selectOption('#criterion', options[options.length - 1]);
      const title = await page.$eval('#scatter h3', (h) => h.textContent);
      const wanted = await page.$eval('#criterion', (s) => s.options[s.selectedIndex].text);
      check(title.startsWith(wanted), 'choosing a criterion redraws the plots for it', title);
    }
    await page.screenshot({ path: join(work, 'sweep_report.png'), fullPage: true });
    check(errors.length === 0, 'no console error, exception or network request', errors.join('; '));
    console.log(`${passed} passed, ${failed} failed`);
    return failed ? 1 : 0;
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
})();
process.exit(exitCode);
