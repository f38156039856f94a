// What the browser tests share: their arguments (AERIE_BINARY SOURCE_DIR
// OUT_DIR) and Debian's chromium driven by playwright-core, or exit 77
// (ctest's "skipped") when either is not installed.

import { existsSync, mkdirSync } from 'node:fs';

export const SKIP = 77;

export async function browserTestSetup(script) {
  const [aerie, sourceDir, outDir] = process.argv.slice(2);
  if (!aerie || !sourceDir || !outDir) {
    console.error(`usage: ${script} AERIE_BINARY SOURCE_DIR OUT_DIR`);
    process.exit(2);
  }
  const chromiumPath = process.env.AERIE_CHROMIUM || '/usr/bin/chromium';
  if (!existsSync(chromiumPath)) {
    console.log(`SKIP: no chromium at ${chromiumPath} (Debian package chromium; scripts/test.sh installs it)`);
    process.exit(SKIP);
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch {
    console.log('SKIP: playwright-core is not installed (npm ci --prefix tests; scripts/test.sh does it)');
    process.exit(SKIP);
  }
  mkdirSync(outDir, { recursive: true });
  return { aerie, sourceDir, outDir, chromium, chromiumPath };
}
