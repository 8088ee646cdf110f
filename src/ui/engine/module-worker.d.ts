// `import url from './x?module-worker'` (vite.config.ts, moduleWorkerWithSharedChunks): the URL of x
// as a module worker that shares the page's chunks.
declare module '*?module-worker' {
  const url: string;
  export default url;
}
