// Before a run: clear the previous run's screenshots and report from artifacts/e2e/.
import { existsSync, readdirSync, rmSync } from "node:fs";
import { join } from "node:path";
import { ARTIFACTS } from "./flow";

export default function globalSetup(): void {
  if (!existsSync(ARTIFACTS)) return;
  for (const f of readdirSync(ARTIFACTS)) if (/\.(png|pdf)$/.test(f)) rmSync(join(ARTIFACTS, f));
}
