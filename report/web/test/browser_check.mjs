// Loads a report.html in headless Chromium with the network off and checks it works:
//   node browser_check.mjs --chromium PATH --page report.html --screenshot out.png
// Prints one JSON object: {ok, console_errors, page_errors, blocked_requests, webgl, time_before,
// time_after, verdict, plots, failure, ms (milliseconds from the start to each step)} and exits 0
// when ok (no console error, no page error, no request left the file, the replay advanced after
// pressing Play), 1 otherwise. --play-ms: how long to let it play after it has started moving,
// before the screenshot.
// Runs from the build tree's report/web folder, where npm installed puppeteer-core.

import path from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

function argument(name, fallback) {
  const at = process.argv.indexOf(name);
  return at >= 0 && at + 1 < process.argv.length ? process.argv[at + 1] : fallback;
}

const chromium = argument('--chromium', '/usr/bin/chromium');
const page_path = path.resolve(argument('--page', 'report.html'));
const screenshot = argument('--screenshot', '');
const play_ms = Number(argument('--play-ms', '300'));

const result = {
  ok: false, console_errors: [], page_errors: [], blocked_requests: [], webgl: false,
  time_before: null, time_after: null, verdict: null, plots: 0, failure: '', ms: {},
};
const t_start = Date.now();
const lap = (name) => { result.ms[name] = Date.now() - t_start; };

let browser = null;
try {
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: [
      '--no-sandbox',  // root in CI containers
      '--disable-gpu-sandbox',
      // WebGL without a GPU: SwiftShader through ANGLE.
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      // Network off: no proxy answers and no host resolves; requests are also intercepted below.
      '--proxy-server=127.0.0.1:9', '--host-resolver-rules=MAP * ~NOTFOUND',
      '--disable-dev-shm-usage',  // containers often have a small /dev/shm
      '--no-first-run', '--no-default-browser-check', '--disable-extensions',
      '--window-size=1400,1800',
    ],
    defaultViewport: { width: 1400, height: 1800 },
  });
  lap('launched');
  const page = await browser.newPage();
  await page.setOfflineMode(true);
  await page.setRequestInterception(true);
  page.on('request', (request) => {
    const url = request.url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) {
      request.continue();
    } else {
      result.blocked_requests.push(url);
      request.abort();
    }
  });
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'assert') {
      result.console_errors.push(message.text());
    }
  });
  page.on('pageerror', (error) => result.page_errors.push(String(error)));

  await page.goto(pathToFileURL(page_path).href, { waitUntil: 'load', timeout: 20000 });
  await page.waitForSelector('body[data-ready="1"]', { timeout: 10000 });
  lap('ready');
  const readTime = () => page.$eval('#replay-time', (e) => Number(e.dataset.time)).catch(() => null);
  result.verdict = await page.$eval('#verdict', (e) => e.dataset.verdict).catch(() => null);
  result.plots = await page.$$eval('.plot', (list) => list.length);
  result.webgl = await page.evaluate(() => !!(window.caperReplay && window.caperReplay.webgl));
  const has_replay = (await page.$('#replay-play')) !== null;
  result.time_before = await readTime();
  if (has_replay) {
    await page.click('#replay-play');
    // Wait for the replay to move (a loaded machine throttles animation frames), then a little
    // longer so that the screenshot shows it playing.
    const start = result.time_before;
    await page.waitForFunction((t) => window.caperReplay.time > t + 0.05, { timeout: 15000 }, start)
      .catch(() => {});
    await new Promise((resolve) => setTimeout(resolve, play_ms));
    result.time_after = await readTime();
    lap('played');
  }
  if (screenshot) await page.screenshot({ path: screenshot, fullPage: false });
  lap('screenshot');

  const problems = [];
  if (result.console_errors.length) problems.push('console errors');
  if (result.page_errors.length) problems.push('page errors');
  if (result.blocked_requests.length) problems.push('network requests');
  if (has_replay && !(result.time_after > result.time_before)) problems.push('replay did not advance');
  result.failure = problems.join(', ');
  result.ok = problems.length === 0;
} catch (error) {
  result.failure = String(error && error.message ? error.message : error);
} finally {
  if (browser) await browser.close().catch(() => {});
}
console.log(JSON.stringify(result));
process.exit(result.ok ? 0 : 1);
