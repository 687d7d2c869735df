// Opens pilco reports in a real browser (headless Chromium through playwright-core) and checks
// what a person would see: no console errors, every chart drawn (its marks counted), the trial
// animation advancing when played, the trial picker redrawing the charts. Keeps screenshots.
//
//   node report_test.js PLAYWRIGHT_CORE_DIR CHROMIUM OUT_DIR REPORT.html[:KIND] ...
// KIND is "run" (default), "evaluate" (a report of a pilco evaluate folder) or "summary"
// (pilco summary --report).
'use strict';

const fs = require('fs');
const path = require('path');

const [playwrightDir, chromium, outDir, ...reports] = process.argv.slice(2);
if (!reports.length) {
  console.error('usage: node report_test.js PLAYWRIGHT_CORE_DIR CHROMIUM OUT_DIR REPORT.html[:KIND]...');
  process.exit(2);
}
const { chromium: browserType } = require(path.resolve(playwrightDir));

let failures = 0;
function check(condition, message) {
  if (condition) {
    console.log('ok   ' + message);
  } else {
    console.log('FAIL ' + message);
    ++failures;
  }
}

// The marks Vega drew into one chart card (SVG renderer): lines, areas and points.
async function marksIn(page, chart) {
  return page.$$eval(`[data-chart="${chart}"] svg .mark-line path, [data-chart="${chart}"] svg .mark-area path, ` +
    `[data-chart="${chart}"] svg .mark-symbol path`, (nodes) => nodes.filter((n) => (n.getAttribute('d') || '').length > 2).length);
}

async function waitReady(page) {
  await page.waitForFunction(() => ['1', 'error'].includes(document.body.dataset.ready), null, { timeout: 60000 });
  return page.evaluate(() => document.body.dataset.ready);
}

async function checkSummary(browser, file) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('file://' + path.resolve(file));
  check(await waitReady(page) === '1', 'summary: every chart has drawn');
  const configurations = await page.evaluate(() => window.pilcoReport.data.configurations.length);
  check(await page.$$eval('table.summary tr', (r) => r.length) === configurations + 1, `summary: the table lists the ${configurations} configurations`);
  check(await marksIn(page, 'summary-curves') >= 2 * configurations, 'summary: a median line and a quartile band per configuration');
  const rules = await page.$$eval('[data-chart="summary-success"] svg .mark-rule.role-mark line', (n) => n.length);
  check(rules === configurations, `summary: one interval per configuration (${rules})`);
  await page.screenshot({ path: path.join(outDir, 'summary.png'), fullPage: true });
  check(errors.length === 0, 'summary: no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  await page.close();
}

async function checkReport(browser, file, kind) {
  const name = path.basename(path.dirname(file)) + '-' + kind;
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const requests = [];
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('blob:') && !r.url().startsWith('data:')) requests.push(r.url()); });

  await page.goto('file://' + path.resolve(file));
  check(await waitReady(page) === '1', `${name}: every chart has drawn`);
  check((await page.title()).startsWith('pilco report: '), `${name}: the title names the scenario`);

  const charts = kind === 'run' ? ['learning-curve', 'model-errors', 'optimisation', 'cost', 'states'] : ['cost', 'states'];
  for (const chart of charts) {
    const marks = await marksIn(page, chart);
    check(marks > 0, `${name}: chart ${chart} has ${marks} marks`);
  }
  // The states chart has one panel per state variable, each with its band and two lines.
  const variables = await page.evaluate(() => window.pilcoReport.data.scenario.state.length);
  check(await marksIn(page, 'states') >= 2 * variables, `${name}: the state chart draws each of the ${variables} variables`);
  check(await page.$$eval('[data-chart] button.csv', (b) => b.length) >= charts.length, `${name}: every chart offers its data as CSV`);
  check(await page.$$eval('.vega-embed details, .vega-embed .vega-actions', (n) => n.length) >= charts.length,
    `${name}: every chart has the PNG/SVG export menu`);

  // The CSV of a chart holds its data.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-chart="cost"] button.csv')]);
  const csv = fs.readFileSync(await download.path(), 'utf8');
  check(/^time,series,cost,low,high\n/.test(csv) && csv.split('\n').length > 10, `${name}: the cost chart's CSV has a header and rows`);

  // The animation: the scrubber moves and the picture changes while it plays.
  const canvas = '[data-chart="animation"] canvas';
  check(await page.$(canvas) !== null, `${name}: the trial has an animation`);
  const before = await page.$eval(canvas, (c) => c.toDataURL());
  const step0 = Number(await page.$eval('[data-chart="animation"] input.scrubber', (s) => s.value));
  await page.click('[data-chart="animation"] button.play');
  await page.waitForTimeout(900);
  const step1 = Number(await page.$eval('[data-chart="animation"] input.scrubber', (s) => s.value));
  const after = await page.$eval(canvas, (c) => c.toDataURL());
  check(step1 > step0, `${name}: playing advances the animation (step ${step0} -> ${step1})`);
  check(before !== after, `${name}: the animation's picture changes`);
  await page.click('[data-chart="animation"] button.play');  // pause
  const paused = Number(await page.$eval('[data-chart="animation"] input.scrubber', (s) => s.value));
  await page.waitForTimeout(400);
  check(Number(await page.$eval('[data-chart="animation"] input.scrubber', (s) => s.value)) === paused, `${name}: pause stops it`);
  // The scrubber sets the time.
  await page.$eval('[data-chart="animation"] input.scrubber', (s) => { s.value = '3'; s.dispatchEvent(new Event('input')); });
  check((await page.$eval('[data-chart="animation"] output.clock', (o) => o.value)).startsWith('step 3 '), `${name}: the scrubber sets the step`);
  await (await page.$('[data-chart="animation"]')).screenshot({ path: path.join(outDir, name + '-animation.png') });
  await page.screenshot({ path: path.join(outDir, name + '-report.png'), fullPage: true });

  // Another trial redraws the per-trial charts.
  const options = await page.$$eval('#trial-picker option', (o) => o.map((x) => x.value));
  if (options.length > 1) {
    await page.selectOption('#trial-picker', options[0]);
    check(await waitReady(page) === '1', `${name}: trial ${options[0]} redraws`);
    check(await marksIn(page, 'states') > 0, `${name}: trial ${options[0]}'s states are drawn`);
    await page.screenshot({ path: path.join(outDir, name + '-trial-' + options[0] + '.png'), fullPage: true });
  }
  check(errors.length === 0, `${name}: no console errors` + (errors.length ? ': ' + errors.join(' | ') : ''));
  check(requests.length === 0, `${name}: no network requests` + (requests.length ? ': ' + requests.join(' ') : ''));
  await page.close();
}

(async () => {
  fs.mkdirSync(outDir, { recursive: true });
  const browser = await browserType.launch({
    executablePath: chromium,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  try {
    for (const spec of reports) {
      const at = spec.lastIndexOf(':');
      const [file, kind] = at > 0 && !spec.endsWith('.html') ? [spec.slice(0, at), spec.slice(at + 1)] : [spec, 'run'];
      if (kind === 'summary') await checkSummary(browser, file);
      else await checkReport(browser, file, kind);
    }
  } finally {
    await browser.close();
  }
  console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
  process.exit(failures ? 1 : 0);
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
