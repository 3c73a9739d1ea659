// Typesets every fragment of a `kinelab derive --format latex` file (fragments are separated by
// blank lines) with Debian's KaTeX, failing on the first it refuses.
const fs = require('fs');
const katex = require('/usr/share/nodejs/katex');
const fragments = fs.readFileSync(process.argv[2], 'utf8').split(/\n\s*\n/).filter((f) => f.trim() !== '');
for (const fragment of fragments) {
  try {
    katex.renderToString(fragment, {throwOnError: true, displayMode: true});
  } catch (e) {
    console.log(e.message + '\nin: ' + fragment.slice(0, 300));
    process.exit(1);
  }
}
console.log(fragments.length + ' fragments typeset');
