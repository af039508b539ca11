 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: canard_wing: coplanar canard + wing, aileron and elevator   
     # Surfaces =   4
     # Strips   = 260
     # Vortices =5200

  Sref =  10.000       Cref =  1.0000       Bref =  10.000    
  Xref =-0.20000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   0.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.00000     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00000
  CZtot =  -0.00000     Cntot =  -0.00000     Cn'tot =  -0.00000

  CLtot =   0.00000
  CDtot =   0.00000
  CDvis =   0.00000     CDind =   0.00000
  CLff  =   0.00000     CDff  =   0.00000    | Trefftz
  CYff  =   0.00000         e =    0.0000    | Plane  

   aileron         =   0.00000
   elevator        =   0.00000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.409748    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.000000
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.000000
 y  mom.  Cm |    Cma =   0.007973    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.000000

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =   0.000000    CLq =   6.960020    CLr =  -0.000000
 y  force CY |    CYp =  -0.000000    CYq =   0.000000    CYr =   0.000000
 x' mom.  Cl'|    Clp =  -0.583989    Clq =  -0.000000    Clr =   0.000000
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -13.949842    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =   0.000000    Cnq =  -0.000000    Cnr =  -0.000000

                  aileron      d1     elevator     d2 
                  ----------------    ----------------
 z' force CL |   CLd1 =  -0.000000   CLd2 =   0.005923
 y  force CY |   CYd1 =   0.000000   CYd2 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.005784   Cld2 =   0.000000
 y  mom.  Cm |   Cmd1 =   0.000000   Cmd2 =   0.021991
 z' mom.  Cn'|   Cnd1 =  -0.000000   Cnd2 =  -0.000000
 Trefftz drag| CDffd1 =   0.000000 CDffd2 =   0.000000
 span eff.   |    ed1 =   0.000000    ed2 =   0.000000



 Neutral point  Xnp =  -0.201474
