/**
 * `npm run calc` (tsx src/cli.ts): the command-line calculator. All behaviour is in src/cli/main.ts;
 * this file only connects it to the process.
 */
import { main } from './cli/main';

main(process.argv.slice(2), process.stdin, process.stdout, process.stderr).then(
  (status) => {
    process.exitCode = status;
  },
  (error: unknown) => {
    process.stderr.write(`internal error: ${error instanceof Error ? error.message : String(error)}\n`);
    process.exitCode = 70;
  },
);
