 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: delta_pointed: flat delta wing, apex at origin, c_root 1, po
     # Surfaces =   2
     # Strips   = 160
     # Vortices =4800

  Sref = 0.50000       Cref = 0.66667       Bref =  1.0000    
  Xref =  0.0000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.00658     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =  -0.00000     Cmtot =  -0.13542
  CZtot =  -0.15303     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot =   0.15312
  CDtot =   0.00411
  CDvis =   0.00000     CDind =   0.00411
  CLff  =   0.15341     CDff  =   0.00379    | Trefftz
  CYff  =   0.00000         e =    0.9889    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   2.181477    CLb =  -0.000000
 y  force CY |    CYa =  -0.000000    CYb =   0.000000
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.062752
 y  mom.  Cm |    Cma =  -1.927085    Cmb =   0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.004388

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   5.905692    CLr =   0.000000
 y  force CY |    CYp =   0.108537    CYq =  -0.000000    CYr =  -0.007590
 x' mom.  Cl'|    Clp =  -0.151592    Clq =   0.000000    Clr =   0.120067
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -5.808075    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =  -0.096906    Cnq =   0.000000    Cnr =  -0.000878

 Neutral point  Xnp =   0.588924

 Clb Cnr / Clr Cnb  =   0.104610    (  > 1 if spirally stable )
