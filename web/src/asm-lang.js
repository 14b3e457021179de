// `.asm` highlighting for CodeMirror: a stream tokenizer over the language's lexical classes
// (keywords, `//` comments, numbers, strings, punctuation). It knows no grammar: the server's
// `check` is the only judge of a file.
import { StreamLanguage } from '@codemirror/language';

// The keywords of lang/src/lexer.rs (Keyword::ALL).
const KEYWORDS = new Set(['use', 'domain', 'type', 'pred', 'action', 'uses', 'pre', 'eff', 'do',
  'problem', 'objects', 'init', 'goal']);
const OPERATORS = new Set(['not', 'and', 'or', 'forall', 'exists', 'let', 'if', 'else', 'for', 'in']);

export const asmLanguage = StreamLanguage.define({
  name: 'asm',
  startState: () => ({ inDo: 0 }),
  token(stream) {
    if (stream.eatSpace()) return null;
    if (stream.match('//')) { stream.skipToEnd(); return 'comment'; }
    if (stream.match(/^"(?:[^"\\]|\\.)*"?/)) return 'string';
    if (stream.match(/^-?\d+(?:\.\d+)?/)) return 'number';
    if (stream.match(/^[A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z_][A-Za-z0-9_]*)*/)) {
      const w = stream.current();
      if (KEYWORDS.has(w)) return 'keyword';
      if (OPERATORS.has(w)) return 'operatorKeyword';
      if (w.includes('::')) return 'namespace';
      if (stream.match(/^\s*\(/, false)) return 'function(variableName)';
      if (stream.match(/^\s*:/, false)) return 'definition(variableName)';
      return 'variableName';
    }
    if (stream.match(/^[{}[\]()]/)) return 'bracket';
    if (stream.match(/^[;,:]/)) return 'punctuation';
    stream.next();
    return 'operator';
  },
  languageData: { commentTokens: { line: '//' } },
});
