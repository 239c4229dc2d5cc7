# Small shared pieces, header only: threads, union-find, small sorts, the tagged hash table, the
# stopwatch and CPU clocks, huge pages, vector arithmetic.
target_sources(meshbrep PRIVATE
  huge_pages.hpp
  number_text.hpp
  parallel.hpp
  point_triangle.hpp
  small_sort.hpp
  stopwatch.hpp
  tagged_hash_table.hpp
  union_find.hpp
  vec3.hpp
)
