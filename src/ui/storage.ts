// localStorage can throw (disabled storage, sandboxed iframes, file:// in some browsers); the app
// works without it, since the URL carries the state.

export function safeStorageGet(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

export function safeStorageSet(key: string, value: string): void {
  try {
    localStorage.setItem(key, value);
  } catch {
    // Not remembering is fine.
  }
}
