import { describe, expect, it } from "vitest";
import { figures } from "../../src/ui/numbers";

describe("figures", () => {
  it("writes a small decimal in scientific notation, not as a run of zeros", () => {
    expect(figures(2.1e-12)).toBe("2.1e-12");
    expect(figures(-1.36e-13)).toBe("-1.4e-13");
    expect(figures(0.0000017783)).toBe("1.8e-6");
    expect(figures(1e-6)).toBe("1e-6");
    expect(figures(0.000021, 3)).toBe("2.1e-5");
  });

  it("writes the rest as sig does", () => {
    expect(figures(0.00021)).toBe("0.00021");
    expect(figures(0.0021)).toBe("0.0021");
    expect(figures(3.14159, 3)).toBe("3.14");
    expect(figures(1234.5)).toBe("1200");
    expect(figures(0)).toBe("0");
    expect(figures(NaN)).toBe("NaN");
    // Rounded up to the threshold: a decimal, as 1e-4 itself is.
    expect(figures(0.0000999)).toBe("0.0001");
  });
});
