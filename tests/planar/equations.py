"""An independent reader of `urdyn derive`'s plain-text equations (the grammar of
docs/planar.md, "Reading the equations"): it parses every printed line of M, C, g, the frame's
pose and its task Jacobian into Python functions, so a test can evaluate exactly what the page
says and compare it with Pinocchio. It shares no code with urdyn.

    eqs = parse(text)            # text = stdout of `urdyn derive ROBOT.urdf [--symbolic]`
    eqs.n                        # number of coordinates
    eqs.value("M12", q, qd)      # evaluates one printed entry
"""
import math
import re

SUB = {c: str(i) for i, c in enumerate("₀₁₂₃₄₅₆₇₈₉")}
SUP = {c: str(i) for i, c in enumerate("⁰¹²³⁴⁵⁶⁷⁸⁹")}
SUP["⁻"] = "-"
MINUS = "−"
DOT = "\u0307"


class ParseError(ValueError):
    pass


class Equations:
    def __init__(self, n, params, entries, frame_axes):
        self.n = n
        self.params = params  # name -> value
        self.entries = entries  # "M12" -> parsed expression
        self.frame_axes = frame_axes  # (a, b) axis names of the pose lines

    def value(self, name, q, qd):
        return evaluate(self.entries[name], self.params, q, qd)


def parse(text):
    lines = text.splitlines()
    n = None
    params = {}
    section = None
    raw = {}
    coords = 0
    frame_axes = None
    for line in lines:
        if not line.startswith("  "):
            section = line
            if line.startswith("forward kinematics of frame"):
                m = re.search(r"position \((\w+), (\w+)\)", line)
                frame_axes = (m.group(1), m.group(2))
            continue
        body = line.strip()
        if section.startswith("coordinates"):
            coords += 1
            continue
        if section.startswith("parameters"):
            m = re.match(r"(\S+) = (\S+)(  \(.*\))?$", body)
            if not m:
                raise ParseError(f"parameter line {line!r}")
            params[m.group(1)] = number(m.group(2))
            continue
        lhs, sep, rhs = body.partition(" = ")
        if not sep:
            raise ParseError(f"no ' = ' in {line!r}")
        raw[lhs] = rhs
    n = coords
    names = sorted(params, key=len, reverse=True)
    entries = {}
    for lhs, rhs in raw.items():
        entries[lhs] = Parser(rhs, n, names).expression()
    return Equations(n, params, entries, frame_axes)


def number(s):
    """A printed number: decimal, `p/q`, `a·10ⁿ`, with U+2212 for minus."""
    s = s.replace(MINUS, "-")
    if "·10" in s:
        mant, exp = s.split("·10")
        return float(mant) * 10.0 ** int("".join(SUP[c] for c in exp))
    if "/" in s:
        p, q = s.split("/")
        return int(p) / int(q)
    return float(s)


class Parser:
    """Recursive descent over one right-hand side."""

    def __init__(self, s, n, params):
        self.s, self.i, self.n, self.params = s, 0, n, params

    def peek(self, k=1):
        return self.s[self.i:self.i + k]

    def eat(self, t):
        if not self.s.startswith(t, self.i):
            raise ParseError(f"expected {t!r} at {self.i} in {self.s!r}")
        self.i += len(t)

    def expression(self):
        terms = []
        sign = 1.0
        if self.peek() == MINUS:
            self.eat(MINUS)
            sign = -1.0
        terms.append((sign, self.term()))
        while self.i < len(self.s):
            if self.s.startswith(" + ", self.i):
                self.eat(" + ")
                terms.append((1.0, self.term()))
            elif self.s.startswith(f" {MINUS} ", self.i):
                self.eat(f" {MINUS} ")
                terms.append((-1.0, self.term()))
            else:
                raise ParseError(f"unexpected {self.s[self.i:]!r} in {self.s!r}")
        return ("sum", terms)

    def term(self):
        coef = 1.0
        factors = []
        c = self.peek()
        if c == "(":
            m = re.match(r"\((\d+)/(\d+)\)", self.s[self.i:])
            if not m:
                raise ParseError(f"bad fraction in {self.s!r}")
            coef = int(m.group(1)) / int(m.group(2))
            self.i += m.end()
        elif c.isdigit():
            m = re.match(r"\d+(\.\d+)?(/\d+)?(·10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+·?)?", self.s[self.i:])
            text = m.group(0)
            self.i += m.end()
            coef = number(text.rstrip("·")) if "·10" in text else number(text)
        while self.i < len(self.s) and not self.s.startswith(" ", self.i):
            factors.append(self.factor())
        if coef == 1.0 and not factors and c not in "(0123456789":
            raise ParseError(f"empty term in {self.s!r}")
        return ("term", coef, factors)

    def subscripts(self):
        start = self.i
        while self.i < len(self.s) and (self.s[self.i] in SUB or self.s[self.i] == ","):
            self.i += 1
        text = self.s[start:self.i]
        if not text:
            raise ParseError(f"subscript expected at {start} in {self.s!r}")
        return text

    def index_list(self, text):
        """`₁₂` = [1, 2] with fewer than 10 coordinates, `₁,₁₂` = [1, 12] otherwise."""
        if self.n >= 10:
            return [int("".join(SUB[c] for c in part)) for part in text.split(",")]
        if "," in text:
            raise ParseError(f"comma in a subscript with {self.n} coordinates: {self.s!r}")
        return [int(SUB[c]) for c in text]

    def power(self):
        start = self.i
        while self.i < len(self.s) and self.s[self.i] in SUP:
            self.i += 1
        return int("".join(SUP[c] for c in self.s[start:self.i])) if self.i > start else 1

    def factor(self):
        rest = self.s[self.i:]
        for f in ("cos(", "sin("):
            if rest.startswith(f):
                self.i += 4
                angle = self.angle()
                self.eat(")")
                return ("trig", f[0] == "s", angle, self.power())
        if rest.startswith("q" + DOT):
            self.i += 2
            idx = self.index_list(self.subscripts())
            if len(idx) != 1:
                raise ParseError(f"q̇ with several subscripts in {self.s!r}")
            return ("qd", idx[0] - 1, self.power())
        for name in self.params:
            if rest.startswith(name):
                self.i += len(name)
                return ("param", name, self.power())
        if rest[:1] in ("c", "s"):
            self.i += 1
            angle = [0] * self.n
            for k in self.index_list(self.subscripts()):
                angle[k - 1] += 1
            return ("trig", rest[0] == "s", angle, self.power())
        if rest[:1] == "q":
            self.i += 1
            idx = self.index_list(self.subscripts())
            return ("q", idx[0] - 1, self.power())
        raise ParseError(f"unknown factor at {rest!r} in {self.s!r}")

    def angle(self):
        angle = [0] * self.n
        sign = 1
        first = True
        while True:
            if first and self.peek() == MINUS:
                self.eat(MINUS)
                sign = -1
            m = re.match(r"\d+", self.s[self.i:])
            k = 1
            if m:
                k = int(m.group(0))
                self.i += m.end()
            self.eat("q")
            idx = self.index_list(self.subscripts())
            angle[idx[0] - 1] += sign * k
            first = False
            if self.s.startswith(" + ", self.i):
                self.eat(" + ")
                sign = 1
            elif self.s.startswith(f" {MINUS} ", self.i):
                self.eat(f" {MINUS} ")
                sign = -1
            else:
                return angle


def evaluate(e, params, q, qd):
    kind = e[0]
    if kind == "sum":
        return sum(s * evaluate(t, params, q, qd) for s, t in e[1])
    if kind == "term":
        v = e[1]
        for f in e[2]:
            v *= evaluate(f, params, q, qd)
        return v
    if kind == "param":
        return params[e[1]] ** e[2]
    if kind == "q":
        return q[e[1]] ** e[2]
    if kind == "qd":
        return qd[e[1]] ** e[2]
    if kind == "trig":
        a = sum(k * x for k, x in zip(e[2], q))
        return (math.sin(a) if e[1] else math.cos(a)) ** e[3]
    raise ValueError(kind)
