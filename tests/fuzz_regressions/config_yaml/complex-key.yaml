# The simuof a few messa colo: "front"
 ?     NULLdep=h_inÿÿÿÿÿÿÿtrinsics: [43.15, 540, 60]
