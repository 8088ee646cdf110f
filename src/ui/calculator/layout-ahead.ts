// A keystroke's answer is in the page long before the browser's next frame: the key's task ends a
// few milliseconds after the key, the frame begins at the next display refresh (up to 16.7 ms
// later), and then styles, lays out and paints the new lines before it can show them. Laying the
// page out at the end of the key's task, in that wait, leaves the frame only the paint: the answer
// shows sooner at no extra work, since the frame finds the layout done (nothing changes the page
// between the two). Not in a task of its own: on a loaded machine that task came after the frame.

/** Brings style and layout of the whole page up to date now (call it once the page is changed). */
export function layOutAhead(): void {
  // Any read of a box's geometry lays the page out.
  void document.documentElement.getBoundingClientRect();
}
