# Reference values for the claims' statistics (issue 31), from R's own implementations where
# R has one and from the textbook definitions where it does not, to check sims/core's
# rank_sum.cpp and equivalence.cpp against an independent implementation.
#   Rscript tests/data/stats/make_reference.R > tests/data/stats/r_reference.tsv
# R (Debian's r-base-core) is needed only to remake this file; the tests read the file.
# Output: one line per value, "case <TAB> quantity <TAB> value"; samples as comma lists.
options(warn = -1)  # wilcox.test warns where ties force the normal approximation
out <- function(case, what, value) {
  cat(case, "\t", what, "\t", paste(sprintf("%.17g", value), collapse = ","), "\n", sep = "")
}

set.seed(31)
pairs <- list(
  # no ties: the exact null distribution (12 against 12, as seed 000's variants)
  untied = list(a = round(rnorm(12, 18, 1.5), 3), b = round(rnorm(12, 17.2, 2.5), 3),
                margin = 1.0),
  # small, no ties
  small = list(a = c(3.1, 4.7, 5.2, 6.9, 8.4), b = c(1.2, 2.5, 3.3, 4.1, 4.4, 5.8, 7.7),
               margin = 0.5),
  # integer counts with ties (generalisation starts solved, 20 against 20)
  counts = list(a = sample(78:95, 20, replace = TRUE), b = sample(74:92, 20, replace = TRUE),
                margin = 10),
  # time to goal with failures counted at a 50 s limit (20 against 20)
  failures = list(a = c(round(runif(17, 12, 16), 2), 50, 50, 50),
                  b = c(round(runif(12, 13, 20), 2), rep(50, 8)), margin = 2.0)
)
for (name in names(pairs)) {
  x <- pairs[[name]]
  out(name, "a", x$a)
  out(name, "b", x$b)
  out(name, "margin", x$margin)
  two <- wilcox.test(x$a, x$b, exact = TRUE, correct = TRUE)
  out(name, "two_sided_p", two$p.value)
  out(name, "w", two$statistic)  # R's W is Mann-Whitney U of a
  above <- wilcox.test(x$a, x$b, mu = -x$margin, alternative = "greater", exact = TRUE)
  below <- wilcox.test(x$a, x$b, mu = x$margin, alternative = "less", exact = TRUE)
  out(name, "at_least_p", above$p.value)
  out(name, "at_most_p", below$p.value)
  out(name, "tost_p", max(above$p.value, below$p.value))
  ties <- length(unique(c(x$a, x$b))) < length(c(x$a, x$b))
  if (!ties) {  # R's interval is the exact order statistics only without ties
    ci <- wilcox.test(x$a, x$b, exact = TRUE, conf.int = TRUE, conf.level = 0.95)
    out(name, "shift", ci$estimate)
    out(name, "shift_low", ci$conf.int[1])
    out(name, "shift_high", ci$conf.int[2])
  }
  # The median's distribution-free interval, from its definition: k the largest count with
  # P(B <= k - 1) <= 0.025, B ~ Binomial(n, 1/2); the interval [x(k), x(n + 1 - k)].
  s <- sort(x$a); n <- length(s)
  k <- max(c(0, which(pbinom(0:(n - 1), n, 0.5) <= 0.025)))
  out(name, "median", median(s))
  if (k >= 1) {
    out(name, "median_low", s[k]); out(name, "median_high", s[n + 1 - k])
    out(name, "median_coverage", 1 - 2 * pbinom(k - 1, n, 0.5))
  }
}

# The sign test against a number.
for (case in list(c(12, 0), c(11, 1), c(9, 3), c(17, 3), c(20, 0), c(6, 6))) {
  name <- paste0("sign_", case[1], "_", case[2])
  out(name, "counts", case)
  out(name, "p", binom.test(case[1], case[1] + case[2], 0.5)$p.value)
}

# Holm over a family.
family <- c(0.008, 0.0063, 0.128, 0.017, 0.198, 0.078, 1.0, 0.774, 4.9e-4, 0.146)
out("holm", "p", family)
out("holm", "adjusted", p.adjust(family, method = "holm"))

# Newcombe's hybrid score interval (Stat. Med. 1998, method 10) from its definition, and the
# one-sided p-values of proportion equivalence by inverting it: the level at which the bound
# reaches the margin (a negative z, a level above 1/2, swaps the bounds).
wilson <- function(y, n, z) {
  p <- y / n; centre <- (p + z^2 / (2 * n)) / (1 + z^2 / n)
  half <- z / (1 + z^2 / n) * sqrt(p * (1 - p) / n + z^2 / (4 * n^2))
  c(max(0, centre - half), min(1, centre + half))
}
newcombe <- function(ya, na, yb, nb, zs) {
  z <- abs(zs); pa <- ya / na; pb <- yb / nb
  wa <- wilson(ya, na, z); wb <- wilson(yb, nb, z)
  low <- pa - pb - sqrt((pa - wa[1])^2 + (wb[2] - pb)^2)
  high <- pa - pb + sqrt((wa[2] - pa)^2 + (pb - wb[1])^2)
  if (zs < 0) c(high, low) else c(low, high)
}
level_where <- function(f, target) {
  z <- uniroot(function(z) f(z) - target, c(-40, 40), tol = 1e-13)$root
  pnorm(z, lower.tail = FALSE)
}
for (case in list(c(20, 20, 7, 20), c(20, 20, 20, 20), c(7, 20, 20, 20), c(15, 20, 12, 20),
                  c(19, 20, 20, 20))) {
  name <- paste0("prop_", paste(case, collapse = "_"))
  out(name, "counts", case)
  ci <- newcombe(case[1], case[2], case[3], case[4], qnorm(0.975))
  out(name, "low", ci[1]); out(name, "high", ci[2])
  low <- function(z) newcombe(case[1], case[2], case[3], case[4], z)[1]
  high <- function(z) newcombe(case[1], case[2], case[3], case[4], z)[2]
  out(name, "at_least_p", level_where(low, -0.15))
  out(name, "at_most_p", level_where(high, 0.15))
}
