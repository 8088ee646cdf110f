// Starts one vite dev server for all browser tests and hands its address to them via `inject('baseUrl')`.
import type { TestProject } from 'vitest/node';
import { createServer, type ViteDevServer } from 'vite';
import { assertChromiumInstalled } from './chromium';

let server: ViteDevServer | undefined;

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  assertChromiumInstalled();
  server = await createServer({
    configFile: 'vite.config.ts',
    logLevel: 'error',
    server: { port: 0, host: '127.0.0.1', strictPort: false },
  });
  await server.listen();
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite dev server did not report an address');
  project.provide('baseUrl', url);
  return async () => {
    await server?.close();
  };
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}
