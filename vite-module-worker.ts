import { relative } from 'node:path';
import type { Plugin } from 'vite';

const MODULE_WORKER = /\?module-worker$/;
const MODULE_WORKER_ID = '\0qlab-module-worker:';

/**
 * `import url from './x?module-worker'`: the URL of x as a module worker built with the page (an
 * entry of this build, not a bundle of its own as `?worker` makes), so that the code it shares
 * with the page, the whole engine for the engine worker, is one chunk that both load. The dev
 * server serves x itself. The single-file build inlines its workers instead (vite.offline.config.ts).
 */
export function moduleWorkerWithSharedChunks(): Plugin {
  let serve = false;
  let root = '';
  return {
    name: 'qlab:module-worker-shared-chunks',
    enforce: 'pre',
    configResolved(config) {
      serve = config.command === 'serve';
      root = config.root;
    },
    async resolveId(source, importer, options) {
      if (!MODULE_WORKER.test(source) || !importer) return null;
      const file = await this.resolve(source.replace(MODULE_WORKER, ''), importer, {
        ...options,
        skipSelf: true,
      });
      // (the query kept: the page's module is then not mistaken for the worker's own script)
      return file && `${MODULE_WORKER_ID}${file.id}?module-worker`;
    },
    load(id) {
      if (!id.startsWith(MODULE_WORKER_ID)) return null;
      const file = id.slice(MODULE_WORKER_ID.length).replace(MODULE_WORKER, '');
      if (serve)
        return `export default new URL(${JSON.stringify(`/${relative(root, file)}`)}, location.href).href;`;
      const ref = this.emitFile({ type: 'chunk', id: file, name: 'engine-worker' });
      return `export default import.meta.ROLLUP_FILE_URL_${ref};`;
    },
  };
}
