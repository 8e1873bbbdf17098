#!/usr/bin/env python3
"""The YAML subset the reference reads (spec_reference.py): block maps, block sequences of flow
items, flow maps / lists, plain and double-quoted scalars, comments."""
import json
import math

# ----------------------------------------------------------------------------------------
# Minimal YAML subset parser
# ----------------------------------------------------------------------------------------


class YamlError(Exception):
    pass


def _strip_comment(line):
    """Remove a '#' comment that is outside double/single quotes."""
    out = []
    q = None
    i = 0
    while i < len(line):
        c = line[i]
        if q:
            out.append(c)
            if c == '\\' and q == '"' and i + 1 < len(line):
                out.append(line[i + 1])
                i += 2
                continue
            if c == q:
                q = None
        else:
            if c in '"\'':
                q = c
            elif c == '#' and (i == 0 or line[i - 1] in ' \t'):
                break
            out.append(c)
        i += 1
    return ''.join(out).rstrip()


def _scalar(tok):
    t = tok.strip()
    if t == '' or t in ('null', '~', 'Null', 'NULL'):
        return None
    if t in ('true', 'True', 'TRUE'):
        return True
    if t in ('false', 'False', 'FALSE'):
        return False
    if t[0] == '"' and t[-1] == '"' and len(t) >= 2:
        return json.loads(t)
    if t[0] == "'" and t[-1] == "'" and len(t) >= 2:
        return t[1:-1].replace("''", "'")
    low = t.lower()
    if low in ('.inf', '+.inf'):
        return math.inf
    if low == '-.inf':
        return -math.inf
    if low == '.nan':
        return math.nan
    try:
        if t.lstrip('+-').isdigit():
            return int(t)
        return float(t)
    except ValueError:
        return t


class _Flow:
    """Parser for a flow collection / scalar (JSON-like YAML)."""

    def __init__(self, s):
        self.s = s
        self.i = 0

    def ws(self):
        while self.i < len(self.s) and self.s[self.i] in ' \t\r\n':
            self.i += 1

    def value(self):
        self.ws()
        if self.i >= len(self.s):
            return None
        c = self.s[self.i]
        if c == '[':
            self.i += 1
            out = []
            self.ws()
            if self.s[self.i] == ']':
                self.i += 1
                return out
            while True:
                out.append(self.value())
                self.ws()
                c = self.s[self.i]
                self.i += 1
                if c == ']':
                    return out
                if c != ',':
                    raise YamlError('bad flow sequence: %r' % self.s)
        if c == '{':
            self.i += 1
            out = {}
            self.ws()
            if self.s[self.i] == '}':
                self.i += 1
                return out
            while True:
                self.ws()
                key = _scalar(self.token(stop=':'))
                if self.s[self.i] != ':':
                    raise YamlError('bad flow map: %r' % self.s)
                self.i += 1
                out[key] = self.value()
                self.ws()
                c = self.s[self.i]
                self.i += 1
                if c == '}':
                    return out
                if c != ',':
                    raise YamlError('bad flow map: %r' % self.s)
        return _scalar(self.token(stop=''))

    def token(self, stop):
        self.ws()
        start = self.i
        if self.i < len(self.s) and self.s[self.i] in '"\'':
            q = self.s[self.i]
            self.i += 1
            while self.i < len(self.s) and self.s[self.i] != q:
                if self.s[self.i] == '\\' and q == '"':
                    self.i += 1
                self.i += 1
            self.i += 1
            tok = self.s[start:self.i]
            self.ws()
            return tok
        while self.i < len(self.s):
            c = self.s[self.i]
            if c in ',]}':
                break
            if c == ':' and (stop == ':' or self.i + 1 >= len(self.s) or
                             self.s[self.i + 1] in ' \t'):
                if stop == ':':
                    break
            self.i += 1
        return self.s[start:self.i]


def parse_flow(s):
    p = _Flow(s)
    v = p.value()
    p.ws()
    if p.i != len(p.s):
        raise YamlError('trailing text in %r' % s)
    return v


def _split_key(text):
    """'key: value' -> (key, value-text); handles a quoted key."""
    if text[0] in '"\'':
        q = text[0]
        j = text.index(q, 1)
        key = _scalar(text[:j + 1])
        rest = text[j + 1:].lstrip()
        if not rest.startswith(':'):
            raise YamlError('expected ":" in %r' % text)
        return key, rest[1:].strip()
    j = 0
    while True:
        j = text.index(':', j)
        if j + 1 == len(text) or text[j + 1] in ' \t':
            return text[:j].strip(), text[j + 1:].strip()
        j += 1


def parse_yaml(text):
    lines = []
    for raw in text.splitlines():
        ln = _strip_comment(raw)
        if ln.strip() == '' or ln.strip() in ('---', '...'):
            continue
        ind = len(ln) - len(ln.lstrip(' '))
        lines.append((ind, ln.strip()))
    if not lines:
        return {}
    pos = [0]

    def block(ind):
        first = lines[pos[0]][1]
        if first.startswith('- ') or first == '-':
            out = []
            while pos[0] < len(lines) and lines[pos[0]][0] == ind and \
                    (lines[pos[0]][1].startswith('- ') or lines[pos[0]][1] == '-'):
                item = lines[pos[0]][1][1:].strip()
                pos[0] += 1
                if item == '':
                    out.append(block(lines[pos[0]][0]))
                elif item[0] in '[{"\'' or ':' not in item:
                    out.append(parse_flow(item))
                else:
                    raise YamlError('block maps inside sequences not supported')
            return out
        out = {}
        while pos[0] < len(lines) and lines[pos[0]][0] == ind:
            key, val = _split_key(lines[pos[0]][1])
            pos[0] += 1
            if val == '':
                if pos[0] < len(lines) and (lines[pos[0]][0] > ind or
                                            (lines[pos[0]][0] == ind and
                                             lines[pos[0]][1].startswith('-'))):
                    out[key] = block(lines[pos[0]][0])
                else:
                    out[key] = None
            else:
                out[key] = parse_flow(val)
        return out

    if lines[0][1][0] in '[{' and len(lines) == 1:
        return parse_flow(lines[0][1])
    if lines[0][1][0] in '[{':
        return parse_flow(' '.join(l for _, l in lines))
    res = block(lines[0][0])
    if pos[0] != len(lines):
        raise YamlError('unparsed line: %r' % (lines[pos[0]],))
    return res
