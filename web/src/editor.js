// The editor pane: CodeMirror (line numbers, undo, search, brackets) with `.asm` highlighting
// and diagnostics as you type, from the server's `check` (the CLI's codes and words): an
// underline at each span, message, code and hint on hover, and a list that jumps to each.
import { basicSetup } from 'codemirror';
import { EditorView, keymap } from '@codemirror/view';
import { EditorState, Compartment } from '@codemirror/state';
import { linter, lintGutter, forceLinting, setDiagnostics } from '@codemirror/lint';
import { indentWithTab } from '@codemirror/commands';
import { asmLanguage } from './asm-lang.js';
import { api } from './api.js';

const editable = new Compartment();

// 1-based line and character column (as `check --json` gives them) to a document offset.
export function offsetOf(doc, line, column) {
  if (line < 1) return 0;
  if (line > doc.lines) return doc.length;
  const l = doc.line(line);
  return Math.min(l.from + Math.max(0, column - 1), l.to);
}

// A diagnostic of the CLI's JSON as CodeMirror's lint wants it.
function toLint(doc, d) {
  const from = offsetOf(doc, d.line, d.column);
  let to = offsetOf(doc, d.end_line, d.end_column);
  if (to <= from) to = Math.min(from + 1, doc.length);
  return {
    from, to,
    severity: d.severity === 'error' ? 'error' : (d.severity === 'warning' ? 'warning' : 'info'),
    source: d.code,
    message: d.hint ? `${d.message}\nhint: ${d.hint}` : d.message,
  };
}

export class Editor {
  constructor(parent, { getPath, onDiagnostics, onChange }) {
    this.getPath = getPath;
    this.onDiagnostics = onDiagnostics;
    this.readOnly = false;
    this.seq = 0;
    // The last plan's "no plan" reasons, shown on the goals they name while the text is the
    // one that was planned (any edit makes them stale, so they go).
    this.planMarks = null;
    this.lastCheck = [];
    const source = async (view) => {
      if (this.readOnly) return [];
      const path = this.getPath();
      if (!path) return [];
      const text = view.state.doc.toString();
      const mine = ++this.seq;
      const started = performance.now();
      const res = await api.check(path, text);
      if (mine !== this.seq) return [];
      const list = Array.isArray(res.json) ? res.json : (res.json?.diagnostics ?? []);
      const doc = view.state.doc;
      const here = list.filter((d) => d.file === path);
      this.onDiagnostics(list, performance.now() - started, res);
      this.lastCheck = here.map((d) => toLint(doc, d));
      return this.lastCheck.concat(this.planned(path, text, doc));
    };
    this.view = new EditorView({
      parent,
      state: EditorState.create({
        doc: '',
        extensions: [
          basicSetup,
          keymap.of([indentWithTab]),
          asmLanguage,
          lintGutter(),
          linter(source, { delay: 300 }),
          editable.of([]),
          EditorView.updateListener.of((u) => { if (u.docChanged) onChange?.(); }),
        ],
      }),
    });
  }

  setDoc(text, readOnly) {
    this.readOnly = readOnly;
    this.lastCheck = [];
    this.planMarks = null;
    this.view.dispatch({
      changes: { from: 0, to: this.view.state.doc.length, insert: text },
      effects: editable.reconfigure(readOnly ? [EditorState.readOnly.of(true), EditorView.editable.of(false)] : []),
      selection: { anchor: 0 },
      scrollIntoView: true,
    });
    forceLinting(this.view);
  }

  text() { return this.view.state.doc.toString(); }

  // Draw a plan's explanation (diagnostics on goal spans) in the editor until the next edit.
  markPlan(list) {
    const path = this.getPath(), text = this.text();
    this.planMarks = list?.length ? { path, text, list } : null;
    const doc = this.view.state.doc;
    this.view.dispatch(setDiagnostics(this.view.state, this.lastCheck.concat(this.planned(path, text, doc))));
  }

  // The plan marks that still belong to this text.
  planned(path, text, doc) {
    const m = this.planMarks;
    if (!m || m.path !== path || m.text !== text) return [];
    return m.list.filter((d) => d.file === path).map((d) => toLint(doc, d));
  }

  // Select a span (1-based lines and columns) and scroll to it.
  jump(line, column = 1, endLine = line, endColumn = null) {
    const doc = this.view.state.doc;
    const from = offsetOf(doc, line, column);
    const to = endColumn == null ? doc.line(Math.min(Math.max(line, 1), doc.lines)).to : offsetOf(doc, endLine, endColumn);
    this.view.dispatch({ selection: { anchor: from, head: Math.max(from, to) }, scrollIntoView: true });
    this.view.focus();
  }

  // The first line whose text matches `re`, 1-based, or 0.
  findLine(re) {
    const doc = this.view.state.doc;
    for (let i = 1; i <= doc.lines; i++) if (re.test(doc.line(i).text)) return i;
    return 0;
  }
}
