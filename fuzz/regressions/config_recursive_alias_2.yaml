ÿÿ: $2
ss: &1
  presax_trieS:alicieΘΘΘchecrows_min:c:
  hidden:
  - 2checrows_minic::_m
  hidden:
  - 0ΘΘΘΘΘΘta&rtgΠ_eentraclσσσσσσσσσσσσσσσσσσσσσσσσσσe_thresxo:es: *1
ss: &2Χ
fill_max:sxoss: &1Χ
fill_max:sapÿÿÿÿÿÿÿuÿÿÿÿσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσsapÿÿÿÿÿÿÿuÿÿÿÿσσσthresxo:es: *1
σσσσσσσσσσσσσσσσσσσσσσσσσσe_thresxo:es: *1
ss: &1Χ
fill_mÿÿÿÿÿÿuÿÿÿÿÿÿÿÿÿÿÿÿl