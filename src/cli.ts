/**
 * `npm run calc` (tsx src/cli.ts): the command-line calculator. All behaviour is in src/cli/main.ts;
 * this file only connects it to the process.
 */
import { main } from './cli/main';

// A reader that stops early (`… | head -c 100`) closes the pipe, and the next write fails with
// EPIPE: that is the reader's choice, not an error, so stop quietly with 0 as Unix tools do.
for (const stream of [process.stdout, process.stderr]) {
  stream.on('error', (error: NodeJS.ErrnoException) => {
    if (error.code === 'EPIPE') process.exit(0);
    process.exitCode = 74; // EX_IOERR: the output could not be written
  });
}

main(process.argv.slice(2), process.stdin, process.stdout, process.stderr).then(
  (status) => {
    process.exitCode ??= status;
  },
  (error: unknown) => {
    process.stderr.write(`internal error: ${error instanceof Error ? error.message : String(error)}\n`);
    process.exitCode = 70;
  },
);
