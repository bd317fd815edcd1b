// The notebook widget's page in headless Chromium, for python/tests/test_widget.py: opens the
// page the Python process serves (argv[2]), screenshots it once its first run is reported
// (argv[3]), then once Python's command has been applied and reported (argv[4]), and exits.
// Python drives the rest (it sets the value, it reads the run back).
import { chromium } from 'playwright-core';

const [url, first, second] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 680 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.__edla_widget && window.__edla_widget.updates >= 1,
    null, { timeout: 180000, polling: 200 });
  await page.waitForTimeout(1500);
  await page.screenshot({ path: first });
  console.log('first run shown');
  await page.waitForFunction(() => window.__edla_widget.commands >= 1, null,
    { timeout: 180000, polling: 200 });
  await page.waitForTimeout(1500);
  await page.screenshot({ path: second });
  console.log('command applied');
} finally {
  await browser.close();
}
