// The optimisation and uncertainty sections' editors: a section of the model document
// (`[optimise]`, `[uncertainty]`) shown as its plain keys and one table per list of tables
// (`[[uncertainty.parameter]]`, `[[optimise.constraint]]`, …), each cell a TOML-like value.
"use strict";

class SectionEditor {
  // `lists`: the section's lists of tables and the keys a new row starts with.
  constructor(root, section, lists, example, changed) {
    this.root = root;
    this.section = section;
    this.lists = lists;
    this.example = example;
    this.changed = changed;
  }

  // "0.15" → 0.15, "[1, 2]" → [1, 2], "true" → true, anything else → the text itself.
  static parse(text) {
    const t = text.trim();
    if (t === "") return undefined;
    try {
      return JSON.parse(t);
    } catch {
      return t;
    }
  }
  static show(v) {
    return typeof v === "string" ? v : JSON.stringify(v);
  }

  render(doc) {
    this.doc = doc;
    const data = doc[this.section];
    this.root.replaceChildren();
    if (!data) {
      const start = document.createElement("button");
      start.textContent = `Add a [${this.section}] section (from the example)`;
      start.addEventListener("click", () => {
        doc[this.section] = structuredClone(this.example);
        this.render(doc);
        this.changed(`added the [${this.section}] section`);
      });
      this.root.append(start);
      return;
    }
    const plain = document.createElement("div");
    for (const [k, v] of Object.entries(data)) {
      if (this.lists[k]) continue;
      plain.append(this.field(`${this.section}.${k}`, v, (x) => {
        if (x === undefined) delete data[k];
        else data[k] = x;
      }));
    }
    this.root.append(plain);
    for (const [list, fresh] of Object.entries(this.lists)) {
      this.root.append(this.table(data, list, fresh));
    }
    const remove = document.createElement("button");
    remove.textContent = `Remove the [${this.section}] section`;
    remove.addEventListener("click", () => {
      delete doc[this.section];
      this.render(doc);
      this.changed(`removed the [${this.section}] section`);
    });
    this.root.append(remove);
  }

  field(key, value, write) {
    const label = document.createElement("label");
    const input = document.createElement("input");
    input.value = SectionEditor.show(value);
    input.size = Math.max(8, input.value.length + 2);
    input.dataset.key = key;
    input.dataset.testid = key;
    input.addEventListener("change", () => {
      const x = SectionEditor.parse(input.value);
      write(x);
      this.changed(`${key} = ${x === undefined ? "(removed)" : SectionEditor.show(x)}`);
    });
    label.append(`${key.split(".").pop()} `, input);
    return label;
  }

  table(data, list, fresh) {
    const rows = data[list] ?? [];
    const keys = [...new Set([...Object.keys(fresh), ...rows.flatMap((r) => Object.keys(r))])];
    // The grid scrolls inside its own box: a wide row never widens a phone's page.
    const box = document.createElement("div");
    box.className = "scroll";
    const title = document.createElement("h4");
    title.textContent = `[[${this.section}.${list}]]`;
    const t = document.createElement("table");
    t.dataset.key = `${this.section}.${list}`;
    const head = t.insertRow();
    for (const k of [...keys, ""]) head.append(Object.assign(document.createElement("th"), { textContent: k }));
    rows.forEach((row, i) => {
      const tr = t.insertRow();
      tr.dataset.key = `${this.section}.${list}[${i}]`;
      for (const k of keys) {
        const input = document.createElement("input");
        input.value = row[k] === undefined ? "" : SectionEditor.show(row[k]);
        input.size = Math.max(6, input.value.length + 1);
        input.dataset.testid = `${this.section}.${list}[${i}].${k}`;
        input.addEventListener("change", () => {
          const x = SectionEditor.parse(input.value);
          if (x === undefined) delete row[k];
          else row[k] = x;
          this.changed(`${this.section}.${list}[${i}].${k} = ${x === undefined ? "(removed)" : SectionEditor.show(x)}`);
        });
        tr.insertCell().append(input);
      }
      const remove = document.createElement("button");
      remove.textContent = "remove";
      remove.addEventListener("click", () => {
        rows.splice(i, 1);
        this.render(this.doc);
        this.changed(`removed ${this.section}.${list}[${i}]`);
      });
      tr.insertCell().append(remove);
    });
    const add = document.createElement("button");
    add.textContent = `Add ${list}`;
    add.addEventListener("click", () => {
      (data[list] ??= []).push(structuredClone(fresh));
      this.render(this.doc);
      this.changed(`added a ${this.section}.${list}`);
    });
    box.append(title, t, add);
    return box;
  }
}

// A study's result table (`id`): a header row, then one row per item.
function resultRows(id, head, body) {
  const t = $(id);
  t.replaceChildren();
  const h = t.insertRow();
  for (const c of head) h.append(Object.assign(document.createElement("th"), { textContent: c }));
  for (const r of body) {
    const tr = t.insertRow();
    for (const c of r) tr.insertCell().textContent = c;
  }
}
